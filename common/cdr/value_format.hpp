// Text forms of a decoded message: YAML like `ros2 topic echo` (fields by name, nested maps,
// lists as "- " items, "---" after each message) and CSV rows of the leaf values with their
// dotted column names ("header.stamp.sec", "samples[2].kappa").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cdr/cdr_decoder.hpp"

namespace curvetrack::cdr {

// Shortest decimal text that reads back as exactly d ("0.1", "1.0", "-2.5e-07", "nan", "inf").
std::string format_real(double d);

// One scalar's text: numbers as above, booleans true/false, strings single-quoted YAML
// ('it''s'). Lists and structs: "".
std::string format_scalar(const Value& v);

// The YAML text of a struct value, every line ending with '\n' (no "---").
std::string to_yaml(const Value& message);

// Leaf values in field order: (column name, text). Strings are given unquoted.
std::vector<std::pair<std::string, std::string>> flatten(const Value& message);

// CSV line (no newline) of the names or the values of flatten(), quoted as RFC 4180 needs.
std::string csv_header(const Value& message);
std::string csv_row(const Value& message);

}  // namespace curvetrack::cdr
