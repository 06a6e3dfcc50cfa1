// The three spellings of a ROS 2 interface type name, and the rmw convention between them:
//   ROS 2 name   curvetrack_msgs/msg/VehicleState          (ros2 topic list -t, .msg packages)
//   IDL name     curvetrack_msgs::msg::VehicleState        (the struct in idl/, the C++ type,
//                                                           the MCAP omgidl schema name)
//   DDS name     curvetrack_msgs::msg::dds_::VehicleState_ (registered on the wire, as rmw_fastrtps
//                                                           and rmw_cyclonedds do)
// The contract's own names are set in one place, dds::MessageTraits (common/dds/message_types.hpp);
// these functions convert names that come from elsewhere: discovery, recordings, command lines.
// A name that is not of the form <package>::<msg|srv|action>::<Type> (in any spelling) is returned
// unchanged: a foreign DDS type is known by its name only.
#pragma once

#include <string>

namespace curvetrack_msgs {

// "pkg::msg::dds_::T_", "pkg::msg::T" or "pkg/msg/T" -> "pkg::msg::T".
std::string idl_type_name(const std::string& name);

// "pkg::msg::dds_::T_", "pkg::msg::T" or "pkg/msg/T" -> "pkg::msg::dds_::T_".
std::string dds_type_name(const std::string& name);

// "pkg::msg::dds_::T_", "pkg::msg::T" or "pkg/msg/T" -> "pkg/msg/T".
std::string ros_type_name(const std::string& name);

}  // namespace curvetrack_msgs
