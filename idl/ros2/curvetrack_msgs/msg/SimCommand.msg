# /NS/sim/command — control a simulated vehicle. QoS: reliable, keep_last 10.
# Field for field idl/SimCommand.idl (tests/idl/ros2_interfaces.py checks it).

uint8 KIND_RESET_POSE=0    # pose from x, y, psi, airspeed
uint8 KIND_RESET_FRENET=1  # pose from path_id, s0 and the tracking error
uint8 KIND_PAUSE=2
uint8 KIND_RESUME=3
uint8 KIND_SET_WIND=4      # wind_x, wind_y, gusts, seed
uint8 GUSTS_NONE=0         # Dryden turbulence levels
uint8 GUSTS_LIGHT=1
uint8 GUSTS_MODERATE=2

std_msgs/Header header
uint8 kind              # KIND_*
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
uint8 gusts             # GUSTS_*
uint32 seed             # gust generator seed
