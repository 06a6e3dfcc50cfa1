// The IDL source of every topic type, embedded at build time (for self-describing recordings).
#pragma once

#include <map>
#include <string>

namespace curvetrack_msgs {

// File name (e.g. "Path.idl") -> its text, exactly as in idl/.
const std::map<std::string, std::string>& idl_files();

// A self-contained IDL text for one type, e.g. "curvetrack_msgs::msg::Path": every included
// file inlined once, in dependency order, with #include lines removed. Empty if unknown.
std::string self_contained_idl(const std::string& type_name);

}  // namespace curvetrack_msgs
