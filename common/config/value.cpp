#include "config/value.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace curvetrack::config {

const char* type_name(ParamType type)
{
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::DoubleList: return "double[]";
    case ParamType::StringList: return "string[]";
  }
  return "?";
}

std::string format_double(double v)
{
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  // Shortest text that reads back to the same double, keeping a ".0" so it still reads as a double.
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace {

std::string format_string(const std::string& s)
{
  bool needs_quotes = s.empty() || s.find_first_of(",[]{}:#\"'") != std::string::npos || s.front() == ' ' ||
                      s.back() == ' ' || s == "true" || s == "false" || s == "null" || s == "~";
  if (!needs_quotes) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    needs_quotes = end != s.c_str() && *end == '\0';
  }
  if (!needs_quotes) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string format_value(const Value& v)
{
  std::ostringstream out;
  switch (type_of(v)) {
    case ParamType::Bool: out << (std::get<bool>(v) ? "true" : "false"); break;
    case ParamType::Int: out << std::get<std::int64_t>(v); break;
    case ParamType::Double: out << format_double(std::get<double>(v)); break;
    case ParamType::String: out << format_string(std::get<std::string>(v)); break;
    case ParamType::DoubleList: {
      out << "[";
      const auto& list = std::get<std::vector<double>>(v);
      for (std::size_t i = 0; i < list.size(); ++i) out << (i ? ", " : "") << format_double(list[i]);
      out << "]";
      break;
    }
    case ParamType::StringList: {
      out << "[";
      const auto& list = std::get<std::vector<std::string>>(v);
      for (std::size_t i = 0; i < list.size(); ++i) out << (i ? ", " : "") << format_string(list[i]);
      out << "]";
      break;
    }
  }
  return out.str();
}

}  // namespace curvetrack::config
