# The topic contract as a ROS 2 interface package: build it in a ROS 2 workspace (colcon build)
# to read and write curvetrack's topics from ROS 2 (ros2 topic echo, rosbag2, rviz, the Foxglove
# bridge). Not part of curvetrack's own build, which generates its types from idl/ with fastddsgen.
# The .msg files say field for field what idl/ says (tests/idl/ros2_interfaces.py, in ctest);
# rmw registers them under the DDS type names curvetrack uses (curvetrack_msgs::msg::dds_::Type_).
cmake_minimum_required(VERSION 3.8)
project(curvetrack_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Airspeed.msg"
  "msg/Clock.msg"
  "msg/ControlCommand.msg"
  "msg/Counter.msg"
  "msg/Diagnostics.msg"
  "msg/EpisodeStart.msg"
  "msg/Gnss.msg"
  "msg/Imu.msg"
  "msg/InputBox.msg"
  "msg/IrlSample.msg"
  "msg/LearnerStatus.msg"
  "msg/MissionRequest.msg"
  "msg/Path.msg"
  "msg/PathSample.msg"
  "msg/Point2.msg"
  "msg/Policy.msg"
  "msg/SimCommand.msg"
  "msg/SimTruth.msg"
  "msg/TrackingStatus.msg"
  "msg/VehicleState.msg"
  DEPENDENCIES builtin_interfaces std_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
