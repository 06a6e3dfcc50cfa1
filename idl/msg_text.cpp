#include "curvetrack_msgs/msg_text.hpp"

#include <functional>
#include <set>

#include "curvetrack_msgs/type_names.hpp"

namespace curvetrack_msgs {

namespace {

const std::set<std::string>& primitive_types()
{
  static const std::set<std::string> types = {"bool",   "byte",  "char",   "float32", "float64",
                                              "int8",   "uint8", "int16",  "uint16",  "int32",
                                              "uint32", "int64", "uint64", "string",  "wstring"};
  return types;
}

// "std_msgs/Header" or "std_msgs/msg/Header" -> "std_msgs/msg/Header" (the key of msg_files()).
std::string file_key(const std::string& dependency)
{
  const auto slash = dependency.find('/');
  if (dependency.find('/', slash + 1) != std::string::npos) return dependency;
  return dependency.substr(0, slash) + "/msg/" + dependency.substr(slash + 1);
}

}  // namespace

std::vector<std::string> msg_dependencies(const std::string& msg_text, const std::string& package)
{
  std::set<std::string> found;
  std::size_t start = 0;
  while (start < msg_text.size()) {
    std::size_t end = msg_text.find('\n', start);
    if (end == std::string::npos) end = msg_text.size();
    std::string line = msg_text.substr(start, end - start);
    start = end + 1;
    line = line.substr(0, line.find('#'));
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    // The type is the first word, less an array suffix ("[]", "[3]", "[<=5]") or a string bound.
    std::string type = line.substr(first, line.find_first_of(" \t", first) - first);
    type = type.substr(0, type.find_first_of("[<"));
    if (type.empty() || primitive_types().count(type) != 0) continue;
    if (type.find('/') == std::string::npos) type.insert(0, package + "/");
    found.insert(type);
  }
  return {found.begin(), found.end()};
}

std::string ros2msg_schema(const std::string& type_name)
{
  const auto& files = msg_files();
  const std::string root = ros_type_name(type_name);
  if (files.find(root) == files.end()) return {};
  const std::string separator(80, '=');
  std::set<std::string> done = {root};
  bool complete = true;
  // rosbag2's order: a type's text, then each type it uses that is not written yet (sorted), each
  // followed at once by the ones that type uses.
  std::function<std::string(const std::string&)> text_of = [&](const std::string& key) {
    const std::string& text = files.at(key);
    std::string out = text;
    for (const std::string& dependency : msg_dependencies(text, key.substr(0, key.find('/')))) {
      const std::string dependency_key = file_key(dependency);
      if (!done.insert(dependency_key).second) continue;
      if (files.find(dependency_key) == files.end()) {
        complete = false;
        continue;
      }
      out.append("\n").append(separator).append("\nMSG: ").append(dependency).append("\n");
      out += text_of(dependency_key);
    }
    return out;
  };
  std::string schema = text_of(root);
  return complete ? schema : std::string();
}

}  // namespace curvetrack_msgs
