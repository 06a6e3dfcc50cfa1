// The six parameter types of a service schema and a value of one of them.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace curvetrack::config {

enum class ParamType { Bool, Int, Double, String, DoubleList, StringList };

// Alternatives in ParamType order, so value.index() == static_cast<size_t>(type).
using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

inline ParamType type_of(const Value& v) { return static_cast<ParamType>(v.index()); }

// "bool", "int", "double", "string", "double[]", "string[]".
const char* type_name(ParamType type);

// YAML-like text: true, 50, 0.5, map, [1, 2.5], [a, b]. Strings that would not read back as
// strings (empty, "50", "true", with ", [ ] :") are double-quoted.
std::string format_value(const Value& v);
std::string format_double(double v);

}  // namespace curvetrack::config
