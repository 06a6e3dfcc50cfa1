#include "learning/yaml_fields.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace curvetrack::learning {

namespace {
int line_of_node(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
}  // namespace

YamlFields::YamlFields(const YAML::Node& node, std::string file, std::string prefix) : node_(node), file_(std::move(file)), prefix_(std::move(prefix))
{
  if (!node_.IsMap()) throw InputError(file_, prefix_, line_of_node(node_), "expected a mapping of key: value");
}

bool YamlFields::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

int YamlFields::line_of(const std::string& key) const
{
  const YAML::Node n = node_[key];
  return n ? line_of_node(n) : line_of_node(node_);
}

void YamlFields::fail(const std::string& key, const std::string& what) const { throw InputError(file_, qualified(key), line_of(key), what); }

YAML::Node YamlFields::get(const std::string& key) const
{
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n || n.IsNull()) fail(key, "missing required key");
  return n;
}

double YamlFields::to_number(const YAML::Node& n, const std::string& key) const
{
  if (!n.IsScalar()) throw InputError(file_, qualified(key), line_of_node(n), "expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file_, qualified(key), line_of_node(n), "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) throw InputError(file_, qualified(key), line_of_node(n), "must be finite");
  return v;
}

double YamlFields::number(const std::string& key) const { return to_number(get(key), key); }
double YamlFields::number(const std::string& key, double fallback) const { return has(key) ? number(key) : (read_.insert(key), fallback); }

long YamlFields::integer(const std::string& key) const
{
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 9e15) fail(key, "expected an integer");
  return static_cast<long>(v);
}
long YamlFields::integer(const std::string& key, long fallback) const { return has(key) ? integer(key) : (read_.insert(key), fallback); }

bool YamlFields::boolean(const std::string& key, bool fallback) const
{
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  const YAML::Node n = get(key);
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, "expected true or false");
}

std::string YamlFields::text(const std::string& key) const
{
  const YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}
std::string YamlFields::text(const std::string& key, const std::string& fallback) const { return has(key) ? text(key) : (read_.insert(key), fallback); }

std::vector<double> YamlFields::numbers(const std::string& key) const
{
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}
std::vector<double> YamlFields::numbers(const std::string& key, std::vector<double> fallback) const
{
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  const YAML::Node n = node_[key];
  if (n.IsSequence() && n.size() == 0) {
    read_.insert(key);
    return {};
  }
  return numbers(key);
}

std::vector<std::vector<double>> YamlFields::matrix(const std::string& key) const
{
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of rows");
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string rk = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence()) throw InputError(file_, qualified(rk), line_of_node(n[i]), "expected a row (list of numbers)");
    std::vector<double> row;
    for (std::size_t j = 0; j < n[i].size(); ++j) row.push_back(to_number(n[i][j], rk + "[" + std::to_string(j) + "]"));
    out.push_back(row);
  }
  return out;
}

YamlFields YamlFields::mapping(const std::string& key) const { return YamlFields(get(key), file_, qualified(key)); }

void YamlFields::refuse_unknown(const std::set<std::string>& also_allowed) const
{
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!read_.count(k) && !also_allowed.count(k)) throw InputError(file_, qualified(k), line_of_node(kv.first), "unknown key");
  }
}

YAML::Node load_yaml_file(const std::string& file)
{
  std::ifstream in(file);
  if (!in) throw InputError(file, "", 0, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    YAML::Node n = YAML::Load(text.str());
    if (!n || n.IsNull()) throw InputError(file, "", 0, "file is empty");
    return n;
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg);
  }
}

}  // namespace curvetrack::learning
