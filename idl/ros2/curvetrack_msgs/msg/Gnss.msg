# /NS/sensors/gnss — a GNSS fix in the local ENU frame. QoS: sensor (best effort, keep_last 5).
# Field for field idl/Gnss.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header  # stamp = measurement time (before latency); frame_id "enu"
bool fix                # false: no fix, the other fields are meaningless
float64 x               # east [m]
float64 y               # north [m]
float64 z               # up [m]
float64 vx              # ground velocity east [m/s]
float64 vy              # ground velocity north [m/s]
float64 vz              # ground velocity up [m/s]
float64 position_std    # 1-sigma horizontal position noise per axis [m]
float64 velocity_std    # 1-sigma velocity noise per axis [m/s]
