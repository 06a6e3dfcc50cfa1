# /NS/sensors/airspeed — true airspeed from a pitot tube. QoS: sensor (best effort, keep_last 5).
# Field for field idl/Airspeed.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header  # stamp = measurement time
float64 airspeed        # true airspeed [m/s]
float64 airspeed_std    # 1-sigma noise [m/s]
