# /NS/control/tracking — the controller's view of the tracking error. QoS: sensor.
# Field for field idl/TrackingStatus.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header  # stamp = time of the state used
uint32 path_id          # path the VTP runs on
float64 x_e             # along-track error, + = ahead of the VTP [m]
float64 y_e             # cross-track error, + = left of the path [m]
float64 psi_e           # heading error psi - psi_d, in (-pi, pi] [rad]
float64 s               # VTP arc length [m]
float64 x_d             # VTP east [m]
float64 y_d             # VTP north [m]
float64 psi_d           # path tangent at the VTP [rad]
float64 kappa_d         # path curvature at the VTP [1/m]
float64 u_bar_v         # feed-forward airspeed v_d [m/s]
float64 u_bar_w         # feed-forward heading rate v_d kappa_d [rad/s]
float64 u_tilde_v       # feedback airspeed [m/s]
float64 u_tilde_w       # feedback heading rate [rad/s]
float64 cost_rate       # E(x_e) + U(u_tilde) [1/s]
bool end_reached        # open path: the VTP holds at the end
