#include "config/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

namespace curvetrack::config {
namespace {

constexpr const char* kParamsKey = "ros__parameters";

int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

// Plain scalars, and explicitly tagged ones other than !!str, are typed by their text; quoted
// scalars and !!str are strings.
bool is_plain(const YAML::Node& n)
{
  const std::string& tag = n.Tag();
  return tag == "?" || (tag.rfind("tag:yaml.org,2002:", 0) == 0 && tag != "tag:yaml.org,2002:str");
}

std::string describe(const YAML::Node& n);

// A scalar as the type its text denotes (ROS 2 YAML typing); quoted scalars are strings.
Value classify_scalar(const YAML::Node& n)
{
  const std::string& s = n.Scalar();
  if (!is_plain(n)) return s;
  static const std::set<std::string> kTrue{"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const std::set<std::string> kFalse{"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  if (kTrue.count(s)) return true;
  if (kFalse.count(s)) return false;
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF")
    return std::numeric_limits<double>::infinity();
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return -std::numeric_limits<double>::infinity();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  const bool numeric_chars = !s.empty() && s.find_first_not_of("0123456789+-.eE") == std::string::npos &&
                             s.find_first_of("0123456789") != std::string::npos;
  if (!numeric_chars) return s;
  if (s.find_first_of(".eE") == std::string::npos) {
    errno = 0;
    char* end = nullptr;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (*end == '\0' && errno != ERANGE) return static_cast<std::int64_t>(i);
  }  // else too large for int64: a double, as YAML reads it
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (*end == '\0') return d;
  return s;
}

std::string describe(const YAML::Node& n)
{
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (n.IsNull()) return "no value";
  const Value v = classify_scalar(n);
  return std::string(type_name(type_of(v))) + " " + format_value(v);
}

// The YAML value of a parameter as a Value of the spec's type, or an InputError.
Value to_value(const YAML::Node& n, const ParamSpec& spec, const std::string& file, int line)
{
  const ParamType type = spec.type();
  const bool is_list = type == ParamType::DoubleList || type == ParamType::StringList;
  if (n.IsNull()) throw InputError(file, spec.key(), line, "has no value");
  if (is_list != n.IsSequence())
    throw InputError(file, spec.key(), line, std::string("expected ") + type_name(type) + ", got " + describe(n));
  auto wrong = [&](const std::string& where, ParamType want, const YAML::Node& got) {
    std::string what = where + "expected " + type_name(want) + ", got " + describe(got);
    if (want == ParamType::String && got.IsScalar()) what += " (quote it for a string: \"" + got.Scalar() + "\")";
    return InputError(file, spec.key(), line_of(got) ? line_of(got) : line, what);
  };
  if (!is_list) {
    const Value v = classify_scalar(n);
    const bool ok = type_of(v) == type || (type == ParamType::Double && type_of(v) == ParamType::Int);
    if (!ok) throw wrong("", type, n);
    return v;
  }
  std::vector<double> doubles;
  std::vector<std::string> strings;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node element = n[i];
    const std::string where = "element " + std::to_string(i) + ": ";
    const ParamType want = type == ParamType::DoubleList ? ParamType::Double : ParamType::String;
    if (!element.IsScalar()) throw wrong(where, want, element);
    const Value v = classify_scalar(element);
    if (want == ParamType::Double) {
      if (type_of(v) == ParamType::Double) doubles.push_back(std::get<double>(v));
      else if (type_of(v) == ParamType::Int) doubles.push_back(static_cast<double>(std::get<std::int64_t>(v)));
      else throw wrong(where, want, element);
    } else {
      if (type_of(v) != ParamType::String) throw wrong(where, want, element);
      strings.push_back(std::get<std::string>(v));
    }
  }
  if (type == ParamType::DoubleList) return doubles;
  return strings;
}

void set_from_yaml(const YAML::Node& value, const std::string& key, int key_line, const std::string& file,
                   ParameterSet& params)
{
  const ParamSpec* spec = params.schema().find(key);
  if (!spec) {
    params.set(key, false, Origin{file, key_line});  // throws the unknown-key error with its hint
    return;
  }
  const int line = value.IsNull() ? key_line : (line_of(value) ? line_of(value) : key_line);
  params.set(key, to_value(value, *spec, file, line), Origin{file, line});
}

// Flattens a ros__parameters map: nested maps become dotted keys.
void apply_parameters(const YAML::Node& map, const std::string& prefix, const std::string& file,
                      std::set<std::string>& seen, ParameterSet& params)
{
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int key_line = line_of(it->first);
    if (!it->first.IsScalar()) throw InputError(file, prefix, key_line, "parameter names must be plain strings");
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    if (it->second.IsMap()) {
      apply_parameters(it->second, key, file, seen, params);
      continue;
    }
    if (!seen.insert(key).second) throw InputError(file, key, key_line, "set twice in the same block");
    set_from_yaml(it->second, key, key_line, file, params);
  }
}

// Walks the node-name levels down to each ros__parameters block; returns how many matched.
int apply_node_blocks(const YAML::Node& map, const std::string& path, const std::string& file, const std::string& node,
                      ParameterSet& params)
{
  int matched = 0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int key_line = line_of(it->first);
    const std::string name = it->first.IsScalar() ? it->first.Scalar() : "";
    if (name == kParamsKey) {
      if (path.empty()) throw InputError(file, name, key_line, "ros__parameters must be under a node name (e.g. 'controller:')");
      if (!node_key_matches(path, node)) continue;
      ++matched;
      if (it->second.IsNull()) continue;  // an empty block
      if (!it->second.IsMap()) throw InputError(file, name, key_line, "expected a map of parameters, got " + describe(it->second));
      std::set<std::string> seen;
      apply_parameters(it->second, "", file, seen, params);
      continue;
    }
    if (name.empty()) throw InputError(file, "", key_line, "node names must be plain strings");
    const std::string child = path.empty() ? name : path + (path.back() == '/' ? "" : "/") + name;
    if (!it->second.IsMap())
      throw InputError(file, child, key_line, "expected a node block with 'ros__parameters:', got " + describe(it->second));
    matched += apply_node_blocks(it->second, child, file, node, params);
  }
  return matched;
}

std::vector<std::string> split_tokens(const std::string& name)
{
  std::vector<std::string> tokens;
  std::stringstream in(name);
  std::string token;
  while (std::getline(in, token, '/'))
    if (!token.empty()) tokens.push_back(token);
  return tokens;
}

bool match_tokens(const std::vector<std::string>& pattern, std::size_t p, const std::vector<std::string>& name, std::size_t n)
{
  if (p == pattern.size()) return n == name.size();
  if (pattern[p] == "**") {
    for (std::size_t k = n; k <= name.size(); ++k)
      if (match_tokens(pattern, p + 1, name, k)) return true;
    return false;
  }
  if (n == name.size()) return false;
  if (pattern[p] != "*" && pattern[p] != name[n]) return false;
  return match_tokens(pattern, p + 1, name, n + 1);
}

}  // namespace

bool node_key_matches(const std::string& node_key, const std::string& node)
{
  std::vector<std::string> pattern = split_tokens(node_key);
  if (node_key.empty() || node_key[0] != '/') pattern.insert(pattern.begin(), "**");
  return match_tokens(pattern, 0, split_tokens(node), 0);
}

void apply_params_yaml(const std::string& yaml, const std::string& file, const std::string& node, ParameterSet& params)
{
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(yaml);
    if (documents.size() > 1)
      throw InputError(file, "", line_of(documents[1]), "a params file holds one YAML document, this one has " +
                                                            std::to_string(documents.size()));
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.is_null() ? 0 : e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  if (!root.IsNull() && !root.IsMap())
    throw InputError(file, "", line_of(root), "expected a map of node names ('<service>: ros__parameters: ...'), got " + describe(root));
  try {
    const int matched = root.IsNull() ? 0 : apply_node_blocks(root, "", file, node, params);
    if (matched == 0)
      throw InputError(file, "", 0, "no block for node '" + node + "' (expected '" + params.schema().service() +
                                        ":' or '/**:' with 'ros__parameters:')");
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.is_null() ? 0 : e.mark.line + 1, "bad YAML: " + e.msg);
  }
}

void apply_params_file(const std::string& path, const std::string& node, ParameterSet& params)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", 0, "parameters file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", 0, "is a directory, not a parameters file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", 0, "cannot read parameters file");
  std::ostringstream text;
  text << in.rdbuf();
  apply_params_yaml(text.str(), path, node, params);
}

void apply_override(const std::string& assignment, ParameterSet& params)
{
  const std::size_t sep = assignment.find(":=");
  if (sep == std::string::npos)
    throw InputError(kCommandLine, "", 0, "-p '" + assignment + "': expected KEY:=VALUE");
  const std::string key = assignment.substr(0, sep);
  const std::string text = assignment.substr(sep + 2);
  const std::string where = "-p '" + assignment + "': ";
  if (key.empty()) throw InputError(kCommandLine, "", 0, where + "empty key");
  const ParamSpec* spec = params.schema().find(key);
  if (!spec) {
    try {
      params.set(key, false, Origin{kCommandLine, 0});
    } catch (const InputError& e) {
      throw InputError(kCommandLine, key, 0, where + e.detail());
    }
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(kCommandLine, key, 0, where + "malformed YAML value: " + e.msg);
  }
  if (value.IsMap()) throw InputError(kCommandLine, key, 0, where + "a map is not a value (use -p " + key + ".NAME:=VALUE)");
  try {
    // "-p policy_file:=" is the empty string, as in ROS 2 (YAML reads nothing as null).
    const bool empty_string = text.empty() && spec->type() == ParamType::String;
    params.set(key, empty_string ? Value(std::string()) : to_value(value, *spec, kCommandLine, 0),
               Origin{kCommandLine, 0});
  } catch (const InputError& e) {
    throw InputError(kCommandLine, key, 0, where + e.detail());
  }
}

}  // namespace curvetrack::config
