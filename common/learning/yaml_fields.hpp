// Strict reading of a YAML mapping for the policy and training files: every key typed and
// range-checked, unknown keys refused, every error an InputError with file, key and line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "core/input_error.hpp"

namespace curvetrack::learning {

class YamlFields {
 public:
  // node must be a mapping; `where` names the file (and prefix the enclosing key, for nested maps).
  YamlFields(const YAML::Node& node, std::string file, std::string prefix = "");

  bool has(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  YAML::Node get(const std::string& key) const;  // required, any type

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  long integer(const std::string& key) const;
  long integer(const std::string& key, long fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key) const;                    // a flow/block sequence
  std::vector<double> numbers(const std::string& key, std::vector<double> fallback) const;
  std::vector<std::vector<double>> matrix(const std::string& key) const;       // a sequence of rows
  YamlFields mapping(const std::string& key) const;

  // Throws for any key not read through this object (or allowed).
  void refuse_unknown(const std::set<std::string>& also_allowed = {}) const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  int line_of(const std::string& key) const;
  std::string qualified(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  double to_number(const YAML::Node& n, const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  mutable std::set<std::string> read_;
};

// Parse a whole file; syntax errors become InputError with the line.
YAML::Node load_yaml_file(const std::string& file);

}  // namespace curvetrack::learning
