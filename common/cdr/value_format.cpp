#include "cdr/value_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace curvetrack::cdr {

std::string format_real(double d)
{
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  char buf[40];
  int digits = 1;
  for (; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  // %g writes 10 with one significant digit as "1e+01": for everyday magnitudes write the same
  // digits positionally ("10", "20", "1500") and keep the exponent for the very large and small.
  std::string out = buf;
  const double magnitude = std::abs(d);
  if (out.find('e') != std::string::npos && magnitude >= 1e-4 && magnitude < 1e15) {
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
    const int decimals = std::max(0, std::min(17, digits - 1 - exponent));
    char fixed[64];
    std::snprintf(fixed, sizeof fixed, "%.*f", decimals, d);
    if (std::strtod(fixed, nullptr) == d) out = fixed;
  }
  // Keep it recognisably a real number: "1" -> "1.0" (and "1e+20" stays as it is).
  if (out.find_first_of(".en") == std::string::npos) out += ".0";
  return out;
}

namespace {

std::string quote_yaml(const std::string& s)
{
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

std::string scalar_text(const Value& v, bool quote_strings)
{
  switch (v.kind) {
    case Value::Kind::kBool: return v.boolean ? "true" : "false";
    case Value::Kind::kInt: return std::to_string(v.integer);
    case Value::Kind::kUint: return std::to_string(v.unsigned_integer);
    case Value::Kind::kFloat: return format_real(v.real);
    case Value::Kind::kString: return quote_strings ? quote_yaml(v.text) : v.text;
    case Value::Kind::kStruct:
    case Value::Kind::kList: return "";
  }
  return "";
}

bool is_scalar(const Value& v) { return v.kind != Value::Kind::kStruct && v.kind != Value::Kind::kList; }

void yaml_struct(const Value& v, const std::string& indent, std::string& out, bool first_line_has_prefix);

// A list under a key: "key:\n<indent>- item" (as ros2 topic echo prints it); "key: []" if empty.
void yaml_list(const Value& v, const std::string& indent, std::string& out)
{
  for (const Value& item : v.items) {
    if (is_scalar(item)) {
      out += indent + "- " + scalar_text(item, true) + "\n";
    } else if (item.kind == Value::Kind::kStruct) {
      out += indent + "- ";
      yaml_struct(item, indent + "  ", out, true);
    } else {  // list of lists (multi-dimensional array)
      out += indent + "-\n";
      yaml_list(item, indent + "  ", out);
    }
  }
}

void yaml_field(const std::string& name, const Value& v, const std::string& indent, std::string& out, bool prefixed)
{
  const std::string lead = prefixed ? "" : indent;
  if (is_scalar(v)) {
    out += lead + name + ": " + scalar_text(v, true) + "\n";
  } else if (v.kind == Value::Kind::kList) {
    if (v.items.empty()) {
      out += lead + name + ": []\n";
    } else {
      out += lead + name + ":\n";
      yaml_list(v, indent, out);
    }
  } else if (v.fields.empty()) {
    out += lead + name + ": {}\n";
  } else {
    out += lead + name + ":\n";
    yaml_struct(v, indent + "  ", out, false);
  }
}

// first_line_has_prefix: the first field goes on a line already started (after "- ").
void yaml_struct(const Value& v, const std::string& indent, std::string& out, bool first_line_has_prefix)
{
  if (v.fields.empty() && first_line_has_prefix) {
    out += "{}\n";
    return;
  }
  bool first = true;
  for (const auto& [name, field] : v.fields) {
    yaml_field(name, field, indent, out, first && first_line_has_prefix);
    first = false;
  }
}

void flatten_into(const std::string& name, const Value& v, std::vector<std::pair<std::string, std::string>>& out)
{
  if (is_scalar(v)) {
    out.emplace_back(name, scalar_text(v, false));
  } else if (v.kind == Value::Kind::kList) {
    for (std::size_t k = 0; k < v.items.size(); ++k) flatten_into(name + "[" + std::to_string(k) + "]", v.items[k], out);
  } else {
    for (const auto& [field, value] : v.fields) flatten_into(name.empty() ? field : name + "." + field, value, out);
  }
}

std::string csv_cell(const std::string& s)
{
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += "\"\"";
    else out += c;
  }
  return out + "\"";
}

}  // namespace

std::string format_scalar(const Value& v) { return scalar_text(v, true); }

std::string to_yaml(const Value& message)
{
  std::string out;
  yaml_struct(message, "", out, false);
  return out;
}

std::vector<std::pair<std::string, std::string>> flatten(const Value& message)
{
  std::vector<std::pair<std::string, std::string>> out;
  flatten_into("", message, out);
  return out;
}

std::string csv_header(const Value& message)
{
  std::string out;
  for (const auto& [name, value] : flatten(message)) out += (out.empty() ? "" : ",") + csv_cell(name);
  return out;
}

std::string csv_row(const Value& message)
{
  std::string out;
  bool first = true;
  for (const auto& [name, value] : flatten(message)) {
    out += (first ? "" : ",") + csv_cell(value);
    first = false;
  }
  return out;
}

}  // namespace curvetrack::cdr
