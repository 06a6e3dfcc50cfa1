#include "curvetrack_msgs/type_names.hpp"

#include <optional>
#include <vector>

namespace curvetrack_msgs {

namespace {

struct RosName {
  std::string package;
  std::string kind;  // msg, srv, action
  std::string type;
};

std::vector<std::string> split(const std::string& text, const std::string& separator)
{
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t at = text.find(separator); at != std::string::npos; at = text.find(separator, start)) {
    out.push_back(text.substr(start, at - start));
    start = at + separator.size();
  }
  out.push_back(text.substr(start));
  return out;
}

bool is_identifier(const std::string& s)
{
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

std::optional<RosName> parse(const std::string& name)
{
  const bool slashes = name.find('/') != std::string::npos;
  std::vector<std::string> parts = split(name, slashes ? "/" : "::");
  if (!slashes && parts.size() == 4 && parts[2] == "dds_" && parts[3].size() > 1 && parts[3].back() == '_') {
    parts[3].pop_back();
    parts.erase(parts.begin() + 2);
  }
  if (parts.size() != 3) return std::nullopt;
  if (parts[1] != "msg" && parts[1] != "srv" && parts[1] != "action") return std::nullopt;
  if (!is_identifier(parts[0]) || !is_identifier(parts[2])) return std::nullopt;
  return RosName{parts[0], parts[1], parts[2]};
}

}  // namespace

std::string idl_type_name(const std::string& name)
{
  const auto n = parse(name);
  return n ? n->package + "::" + n->kind + "::" + n->type : name;
}

std::string dds_type_name(const std::string& name)
{
  const auto n = parse(name);
  return n ? n->package + "::" + n->kind + "::dds_::" + n->type + "_" : name;
}

std::string ros_type_name(const std::string& name)
{
  const auto n = parse(name);
  return n ? n->package + "/" + n->kind + "/" + n->type : name;
}

}  // namespace curvetrack_msgs
