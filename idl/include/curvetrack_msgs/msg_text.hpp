// The ROS 2 .msg text of every topic type and of the ROS 2 types they use, embedded at build time
// from idl/ros2 (for recordings in the ros2msg schema encoding that ROS 2 tooling reads natively).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace curvetrack_msgs {

// ROS 2 name (e.g. "curvetrack_msgs/msg/Path", "std_msgs/msg/Header") -> the .msg file's text,
// exactly as in idl/ros2/curvetrack_msgs/msg and idl/ros2/dependencies/<package>/msg.
const std::map<std::string, std::string>& msg_files();

// The types a .msg text uses, as written in it and made absolute ("Point2" -> "curvetrack_msgs/Point2"
// in package curvetrack_msgs, "std_msgs/Header" as is), sorted and once each; primitives are left out.
std::vector<std::string> msg_dependencies(const std::string& msg_text, const std::string& package);

// The ros2msg schema of one type, in any spelling of its name (type_names.hpp), as the MCAP format
// registry and rosbag2 lay it out: the type's .msg text, then each type it uses, directly or not,
// once, depth first in sorted order, after a line of 80 '=' and a line "MSG: <package>/<Type>".
// Empty if the type or one it uses has no .msg here.
std::string ros2msg_schema(const std::string& type_name);

}  // namespace curvetrack_msgs
