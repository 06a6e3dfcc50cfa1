# /NS/sim/command — control a simulated vehicle. QoS: reliable, keep_last 10.
# Field for field idl/SimCommand.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header
uint8 kind              # 0 RESET_POSE, 1 RESET_FRENET, 2 PAUSE, 3 RESUME, 4 SET_WIND
string vehicle          # target vehicle namespace, e.g. "/uav1" (several vehicles per sim)
uint32 episode          # training episode id, echoed into samples
# RESET_POSE
float64 x               # east [m]
float64 y               # north [m]
float64 psi             # heading [rad]
float64 airspeed        # initial airspeed [m/s]
# RESET_FRENET: pose = VTP at arc length s0 on path path_id, offset by the error
uint32 path_id
float64 s0              # VTP arc length at the reset [m]
float64 x_e             # along-track error [m]
float64 y_e             # cross-track error [m]
float64 psi_e           # heading error [rad]
# SET_WIND
float64 wind_x          # steady wind east [m/s]
float64 wind_y          # steady wind north [m/s]
uint8 gusts             # Dryden: 0 none, 1 light, 2 moderate
uint32 seed             # gust generator seed
