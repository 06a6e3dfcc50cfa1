// Which topics a recorder records (and a replay republishes): by namespace and by allow/deny
// lists of name patterns, where '*' matches any run of characters ('/' included) and '?' one.
//   namespaces {}            every namespace;  {"/uav1", "/"}: topics under /uav1, and the
//                            root-level ones such as /clock ("/" means "directly under /")
//   allow {}                 every topic; else only those matching one pattern
//   deny                     topics matching any pattern are left out (deny wins over allow)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace curvetrack::recorder {

// A bad namespace or pattern. list() says which list holds it ("namespaces", "allow" or "deny"),
// so a caller can name the parameter key or command-line flag it came from.
class TopicFilterError : public std::invalid_argument {
 public:
  TopicFilterError(std::string list, const std::string& what) : std::invalid_argument(what), list_(std::move(list)) {}
  const std::string& list() const { return list_; }

 private:
  std::string list_;
};

// Glob match of a whole name: '*' any run (possibly empty), '?' one character.
bool wildcard_match(const std::string& pattern, const std::string& name);

class TopicFilter {
 public:
  TopicFilter() = default;
  // Throws TopicFilterError naming the bad entry: a namespace must be a valid ROS 2 namespace; a
  // pattern may hold only topic-name characters, '/', '*' and '?'.
  TopicFilter(std::vector<std::string> namespaces, std::vector<std::string> allow, std::vector<std::string> deny);

  // name: a fully qualified ROS 2 topic name, e.g. "/uav1/state".
  bool accepts(const std::string& name) const;

  const std::vector<std::string>& namespaces() const { return namespaces_; }
  const std::vector<std::string>& allow() const { return allow_; }
  const std::vector<std::string>& deny() const { return deny_; }

 private:
  std::vector<std::string> namespaces_;
  std::vector<std::string> allow_;
  std::vector<std::string> deny_;
};

// "a,b, c" -> {"a", "b", "c"} (empty items dropped).
std::vector<std::string> split_list(const std::string& text);

}  // namespace curvetrack::recorder
