# /NS/sensors/imu — IMU/AHRS attitude and rates. QoS: sensor (best effort, keep_last 5).
# Field for field idl/Imu.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header  # stamp = measurement time; frame_id "body"
float64 heading         # yaw psi, ENU, from +x (east) counter-clockwise, in (-pi, pi] [rad]
float64 roll            # bank angle, + = right wing down [rad]
float64 pitch           # + = nose up [rad]
float64 yaw_rate        # d(psi)/dt [rad/s]
float64 heading_std     # 1-sigma heading noise [rad]
float64 yaw_rate_std    # 1-sigma yaw-rate noise [rad/s]
