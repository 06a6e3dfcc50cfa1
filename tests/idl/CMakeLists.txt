# idl/: the ROS 2 interface package (idl/ros2/curvetrack_msgs) says field for field what the IDL says.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME ros2_interfaces
  COMMAND ${Python3_EXECUTABLE} -W error ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_interfaces.py ${PROJECT_SOURCE_DIR})
set_tests_properties(ros2_interfaces PROPERTIES LABELS "unit;idl" TIMEOUT 60)
