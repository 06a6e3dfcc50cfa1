// ROS 2 naming rules, so topics seen by ROS 2 tooling look like ROS 2 topics:
//   namespace   "/" or "/tok/tok"        (absolute, no trailing "/", no "//")
//   node name   "tok"                    (no "/")
//   topic name  "/abs/tok", "rel/tok", "~", "~/priv"   (relative names resolve against the node)
// where a token is [A-Za-z_][A-Za-z0-9_]* (no leading digit). A fully qualified topic "/ns/topic"
// maps to the DDS topic "rt/ns/topic" (the ROS 2 prefix for plain topics).
// Every *_error function returns "" when the name is valid, else a one-line reason; the
// validate_* / resolve_* functions throw names::NameError (a std::invalid_argument) with it.
#pragma once

#include <stdexcept>
#include <string>

namespace curvetrack::names {

class NameError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Longest fully qualified topic name ROS 2 accepts (rmw: 255 minus the DDS prefix room).
constexpr std::size_t kMaxTopicLength = 247;
// Longest node name / namespace ROS 2 accepts.
constexpr std::size_t kMaxNodeNameLength = 255;
constexpr std::size_t kMaxNamespaceLength = kMaxTopicLength - 2;

std::string namespace_error(const std::string& ns);
std::string node_name_error(const std::string& name);
// Checks a topic name as written (absolute, relative or "~"-private), before resolution.
std::string topic_name_error(const std::string& topic);

void validate_namespace(const std::string& ns);
void validate_node_name(const std::string& name);
void validate_topic_name(const std::string& topic);

// As rcl does for a node's namespace: "" -> "/", "uav1" -> "/uav1"; then validates (throws).
std::string normalize_namespace(const std::string& ns);

// "/uav1" + "controller" -> "/uav1/controller"; "/" + "sim" -> "/sim". Validates both (throws).
std::string fully_qualified_node_name(const std::string& ns, const std::string& node_name);

// Resolves a topic name for a node: absolute names stay ("/clock"), relative names are put
// under the namespace ("state" in "/uav1" -> "/uav1/state"), "~" names under the node
// ("~/status" for /uav1/controller -> "/uav1/controller/status"). Validates everything (throws).
std::string resolve_topic_name(const std::string& topic, const std::string& ns, const std::string& node_name);

// "/uav1/state" -> "rt/uav1/state". The argument must be a valid absolute topic name (throws).
std::string to_dds_topic_name(const std::string& fully_qualified_topic);
// "rt/uav1/state" -> "/uav1/state"; throws for a DDS topic that is not a ROS 2 plain topic.
std::string from_dds_topic_name(const std::string& dds_topic);

}  // namespace curvetrack::names
