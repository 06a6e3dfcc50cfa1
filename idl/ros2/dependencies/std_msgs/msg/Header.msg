# ROS 2's std_msgs/msg/Header, by its fields: the dependency text that curvetrack's ros2msg MCAP
# schemas carry (a ROS 2 workspace has its own). Field for field idl/Header.idl
# (tests/idl/ros2_interfaces.py checks it).

builtin_interfaces/Time stamp  # when the data is valid
string frame_id                # frame of the data
