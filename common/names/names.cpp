#include "names/names.hpp"

#include <cctype>

namespace curvetrack::names {
namespace {

bool is_token_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Checks "tok/tok/..." (no leading or trailing "/"); `what` names the thing for the message.
std::string tokens_error(const std::string& body, const std::string& full, const std::string& what)
{
  std::size_t start = 0;
  while (start <= body.size()) {
    const std::size_t end = body.find('/', start);
    const std::string token = body.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (token.empty()) {
      if (end != std::string::npos || start == body.size())
        return what + " " + quoted(full) + (start == body.size() && start > 0 ? " must not end with '/'" : " must not contain '//'");
    }
    for (char c : token) {
      if (!is_token_char(c))
        return what + " " + quoted(full) + " has the character '" + std::string(1, c) +
               "' (allowed: letters, digits, '_', '/')";
    }
    if (std::isdigit(static_cast<unsigned char>(token[0])))
      return what + " " + quoted(full) + " has the token " + quoted(token) + " starting with a digit";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

}  // namespace

std::string namespace_error(const std::string& ns)
{
  if (ns.empty()) return "namespace must not be empty (use '/')";
  if (ns[0] != '/') return "namespace " + quoted(ns) + " must be absolute (start with '/')";
  if (ns.size() > kMaxNamespaceLength)
    return "namespace " + quoted(ns) + " is longer than " + std::to_string(kMaxNamespaceLength) + " characters";
  if (ns == "/") return "";
  return tokens_error(ns.substr(1), ns, "namespace");
}

std::string node_name_error(const std::string& name)
{
  if (name.empty()) return "node name must not be empty";
  if (name.size() > kMaxNodeNameLength)
    return "node name " + quoted(name) + " is longer than " + std::to_string(kMaxNodeNameLength) + " characters";
  if (name.find('/') != std::string::npos)
    return "node name " + quoted(name) + " must not contain '/' (put the namespace in --ns)";
  return tokens_error(name, name, "node name");
}

std::string topic_name_error(const std::string& topic)
{
  if (topic.empty()) return "topic name must not be empty";
  if (topic == "~") return "";
  std::string body = topic;
  if (topic[0] == '~') {
    if (topic[1] != '/') return "topic name " + quoted(topic) + ": '~' must be followed by '/'";
    body = topic.substr(2);
  } else if (topic[0] == '/') {
    body = topic.substr(1);
  }
  if (body.empty()) return "topic name " + quoted(topic) + " must not end with '/'";
  if (body.find('~') != std::string::npos)
    return "topic name " + quoted(topic) + ": '~' is allowed only as the first character";
  return tokens_error(body, topic, "topic name");
}

void validate_namespace(const std::string& ns)
{
  if (auto why = namespace_error(ns); !why.empty()) throw NameError(why);
}

void validate_node_name(const std::string& name)
{
  if (auto why = node_name_error(name); !why.empty()) throw NameError(why);
}

void validate_topic_name(const std::string& topic)
{
  if (auto why = topic_name_error(topic); !why.empty()) throw NameError(why);
}

std::string normalize_namespace(const std::string& ns)
{
  std::string out = ns.empty() ? "/" : (ns[0] == '/' ? ns : "/" + ns);
  validate_namespace(out);
  return out;
}

std::string fully_qualified_node_name(const std::string& ns, const std::string& node_name)
{
  validate_namespace(ns);
  validate_node_name(node_name);
  return (ns == "/" ? std::string() : ns) + "/" + node_name;
}

std::string resolve_topic_name(const std::string& topic, const std::string& ns, const std::string& node_name)
{
  validate_topic_name(topic);
  validate_namespace(ns);
  std::string resolved;
  if (topic[0] == '/') {
    resolved = topic;
  } else if (topic[0] == '~') {
    resolved = fully_qualified_node_name(ns, node_name) + topic.substr(1);
  } else {
    resolved = (ns == "/" ? std::string() : ns) + "/" + topic;
  }
  if (resolved.size() > kMaxTopicLength)
    throw NameError("topic name " + quoted(resolved) + " is longer than " + std::to_string(kMaxTopicLength) + " characters");
  return resolved;
}

std::string to_dds_topic_name(const std::string& fully_qualified_topic)
{
  validate_topic_name(fully_qualified_topic);
  if (fully_qualified_topic[0] != '/')
    throw NameError("topic name " + quoted(fully_qualified_topic) + " is not fully qualified (resolve it first)");
  if (fully_qualified_topic.size() > kMaxTopicLength)
    throw NameError("topic name " + quoted(fully_qualified_topic) + " is longer than " + std::to_string(kMaxTopicLength) + " characters");
  return "rt" + fully_qualified_topic;
}

std::string from_dds_topic_name(const std::string& dds_topic)
{
  if (dds_topic.rfind("rt/", 0) != 0)
    throw NameError("DDS topic " + quoted(dds_topic) + " is not a ROS 2 topic (no 'rt/' prefix)");
  std::string topic = dds_topic.substr(2);
  validate_topic_name(topic);
  return topic;
}

}  // namespace curvetrack::names
