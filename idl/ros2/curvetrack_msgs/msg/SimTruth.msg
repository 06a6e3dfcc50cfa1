# /NS/sim/truth — the simulated vehicle's true state. QoS: sensor (best effort, keep_last 5).
# Field for field idl/SimTruth.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header    # stamp = sim time of this state; frame_id "enu"
uint64 step               # sim step index since the last reset
uint32 episode            # episode id of the last reset (0 before any)
float64 x                 # east [m]
float64 y                 # north [m]
float64 z                 # up [m]
float64 psi               # heading (yaw), from +x counter-clockwise [rad]
float64 roll              # [rad]
float64 pitch             # [rad]
float64 airspeed          # true airspeed [m/s]
float64 vx                # ground velocity east [m/s]
float64 vy                # ground velocity north [m/s]
float64 yaw_rate          # d(psi)/dt [rad/s]
float64 wind_x            # wind east, steady + gust [m/s]
float64 wind_y            # wind north [m/s]
float64 wind_z            # wind up [m/s]
float64 u_v               # airspeed command applied over the last step (after clipping) [m/s]
float64 u_w               # heading-rate command applied over the last step [rad/s]
uint64 clipped_commands   # commands outside the input box so far (must stay 0 for the IRL policy)
float64 altitude_command  # the altitude the vehicle is flown at (its autopilot's setpoint) [m]
bool crashed              # the vehicle reached the ground (floor_altitude): the last sample until a reset
