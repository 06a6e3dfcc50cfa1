<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>curvetrack_msgs</name>
  <version>0.1.0</version>
  <description>
    The curvetrack topic contract (idl/ of the curvetrack repository) as ROS 2 messages, so that
    ROS 2 nodes and tools read and write curvetrack's topics.
  </description>
  <maintainer email="maintainers@users.noreply.curvetrack.example">curvetrack maintainers</maintainer>
  <!-- The repository declares no license yet: rosidl needs one named here when it does. -->
  <license>TODO</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
