# /NS/sim/episode — the sim's acknowledgement that a vehicle was reset: where and when a new
# episode starts. The controller restarts its VTP from it (s0 at t0 = header.stamp) and tags its
# commands and IRL samples with the episode. QoS: latched (reliable, transient_local, keep_last 1).
# Field for field idl/EpisodeStart.idl (tests/idl/ros2_interfaces.py checks it).

uint8 KIND_RESET_POSE=0
uint8 KIND_RESET_FRENET=1

std_msgs/Header header  # stamp = sim time at which the reset pose holds (t0)
string vehicle          # vehicle namespace, e.g. "/uav1"
uint32 episode          # id from the SimCommand that asked for the reset
uint8 kind              # KIND_*: the SimCommand kind applied
uint32 path_id          # path the Frenet reset refers to (0 for a pose reset)
float64 s0              # VTP arc length at t0 [m]
float64 x               # reset pose east [m]
float64 y               # reset pose north [m]
float64 psi             # reset heading [rad]
float64 x_e             # requested along-track error [m]
float64 y_e             # requested cross-track error [m]
float64 psi_e           # requested heading error [rad]
