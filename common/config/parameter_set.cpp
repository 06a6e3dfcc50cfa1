#include "config/parameter_set.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace curvetrack::config {

ParameterSet::ParameterSet(Schema schema) : schema_(std::make_shared<const Schema>(std::move(schema)))
{
  for (const auto& spec : schema_->specs()) entries_.emplace(spec.key(), Entry{spec.default_value(), Origin{}});
}

void ParameterSet::set(const std::string& key, Value v, const Origin& origin)
{
  const ParamSpec* spec = schema_->find(key);
  if (!spec) {
    std::string what = "unknown parameter for '" + schema_->service() + "'";
    if (auto near = schema_->closest_key(key); !near.empty()) what += " (did you mean '" + near + "'?)";
    throw InputError(origin.file, key, origin.line, what + "; see --help");
  }
  // YAML writes 50 for 50.0; a double key takes it (ROS 2 would not, which only annoys).
  if (spec->type() == ParamType::Double && type_of(v) == ParamType::Int)
    v = static_cast<double>(std::get<std::int64_t>(v));
  if (type_of(v) != spec->type())
    throw InputError(origin.file, key, origin.line,
                     std::string("expected ") + type_name(spec->type()) + ", got " + type_name(type_of(v)) + " " +
                         format_value(v));
  if (auto why = spec->violation(v); !why.empty()) throw InputError(origin.file, key, origin.line, why);
  entries_[key] = Entry{std::move(v), origin};
}

const ParameterSet::Entry& ParameterSet::entry(const std::string& key) const
{
  auto it = entries_.find(key);
  if (it == entries_.end())
    throw std::logic_error("parameter '" + key + "' is not declared in the schema of '" + schema_->service() + "'");
  return it->second;
}

template <class T>
const T& ParameterSet::typed(const std::string& key, ParamType type) const
{
  const Entry& e = entry(key);
  if (type_of(e.value) != type)
    throw std::logic_error("parameter '" + key + "' is " + type_name(type_of(e.value)) + ", read as " + type_name(type));
  return std::get<T>(e.value);
}

bool ParameterSet::get_bool(const std::string& key) const { return typed<bool>(key, ParamType::Bool); }
std::int64_t ParameterSet::get_int(const std::string& key) const { return typed<std::int64_t>(key, ParamType::Int); }
double ParameterSet::get_double(const std::string& key) const { return typed<double>(key, ParamType::Double); }
const std::string& ParameterSet::get_string(const std::string& key) const
{
  return typed<std::string>(key, ParamType::String);
}
const std::vector<double>& ParameterSet::get_double_list(const std::string& key) const
{
  return typed<std::vector<double>>(key, ParamType::DoubleList);
}
const std::vector<std::string>& ParameterSet::get_string_list(const std::string& key) const
{
  return typed<std::vector<std::string>>(key, ParamType::StringList);
}

std::string ParameterSet::get_path(const std::string& key) const
{
  const std::string& value = get_string(key);
  if (value.empty()) return value;
  std::filesystem::path file(value);
  const Origin& o = origin(key);
  if (file.is_relative() && !o.file.empty() && o.file != kCommandLine)
    file = std::filesystem::path(o.file).parent_path() / file;
  return file.lexically_normal().string();
}

const Value& ParameterSet::value(const std::string& key) const { return entry(key).value; }
const Origin& ParameterSet::origin(const std::string& key) const { return entry(key).origin; }

InputError ParameterSet::error(const std::string& key, const std::string& what) const
{
  const Origin& o = origin(key);
  return InputError(o.file.empty() ? "<default>" : o.file, key, o.line, what);
}

std::string ParameterSet::to_yaml(const std::string& node) const
{
  std::ostringstream out;
  out << node << ":\n  ros__parameters:\n";
  for (const auto& spec : schema_->specs()) {
    const Entry& e = entries_.at(spec.key());
    out << "    " << spec.key() << ": " << format_value(e.value) << "  # ";
    if (e.origin.file.empty()) out << "default";
    else out << e.origin.file << (e.origin.line > 0 ? ":" + std::to_string(e.origin.line) : "");
    out << "\n";
  }
  return out.str();
}

}  // namespace curvetrack::config
