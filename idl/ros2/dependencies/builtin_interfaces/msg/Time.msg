# ROS 2's builtin_interfaces/msg/Time, by its fields: the dependency text that curvetrack's ros2msg
# MCAP schemas carry (a ROS 2 workspace has its own). Field for field idl/Time.idl
# (tests/idl/ros2_interfaces.py checks it).

int32 sec       # seconds since the clock's epoch
uint32 nanosec  # nanoseconds past sec, in [0, 1e9)
