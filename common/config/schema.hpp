// A service's declared parameters: every key has a type, a default, optional constraints
// (range or enum, list size), a unit and a one-line doc. Declared once in code:
//
//   config::Schema schema("controller", "Tracks the mission path with the learned policy.");
//   schema.add_double("control_rate", 50.0, "Hz", "control loop rate").range(1.0, 1000.0);
//   schema.add_string("kind", "tanh", "controller law").one_of({"tanh", "pid"});
//   schema.add_double_list("q_diag", {1.0, 1.0, 1.0}, "1", "state cost Q diagonal").size(3).min(0.0);
//
// Keys are ROS 2 parameter names: tokens [A-Za-z0-9_] joined by '.', where "a.b" is what a
// nested YAML map `a: {b: ...}` flattens to. Mistakes of the service author (bad key, range
// on a string, default outside its own range, duplicate key) throw std::logic_error at
// declaration, so they show up in the first test run, not in the field.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "config/value.hpp"

namespace curvetrack::config {

class ParamSpec {
 public:
  ParamSpec(std::string key, Value default_value, std::string unit, std::string doc);

  // Numeric bounds (int, double, and each element of a double[]). Inclusive unless named so.
  ParamSpec& range(double min, double max);  // min <= v <= max
  ParamSpec& min(double min);                // v >= min
  ParamSpec& max(double max);                // v <= max
  ParamSpec& greater_than(double bound);     // v > bound
  ParamSpec& less_than(double bound);        // v < bound
  // Allowed strings (string, and each element of a string[]).
  ParamSpec& one_of(std::vector<std::string> allowed);
  // List length (double[] and string[]).
  ParamSpec& size(std::size_t n);
  ParamSpec& min_size(std::size_t n);

  const std::string& key() const { return key_; }
  ParamType type() const { return type_of(default_); }
  const Value& default_value() const { return default_; }
  const std::string& unit() const { return unit_; }
  const std::string& doc() const { return doc_; }
  const std::vector<std::string>& allowed() const { return allowed_; }

  // "[1, 1000]", "(0, inf)", ">= 0", "{tanh, pid}", "size 3" ...; "" when unconstrained.
  std::string constraint_text() const;
  // "" when v (of this spec's type) satisfies the constraints, else why not.
  std::string violation(const Value& v) const;

 private:
  struct Bound {
    double value;
    bool inclusive;
  };
  ParamSpec& set_lower(Bound b);
  ParamSpec& set_upper(Bound b);
  void require_numeric(const char* what) const;
  void check_default() const;
  std::string number_violation(double v) const;
  std::string string_violation(const std::string& v) const;

  std::string key_;
  Value default_;
  std::string unit_;
  std::string doc_;
  std::optional<Bound> lower_;
  std::optional<Bound> upper_;
  std::vector<std::string> allowed_;
  std::optional<std::size_t> exact_size_;
  std::optional<std::size_t> min_size_;
};

class Schema {
 public:
  // Every schema declares `use_sim_time` (bool, false), as every ROS 2 node does, so one
  // `/**: ros__parameters: {use_sim_time: true}` block switches a whole launch to sim time.
  explicit Schema(std::string service, std::string summary = "");

  ParamSpec& add_bool(const std::string& key, bool default_value, const std::string& doc);
  ParamSpec& add_int(const std::string& key, std::int64_t default_value, const std::string& unit, const std::string& doc);
  ParamSpec& add_double(const std::string& key, double default_value, const std::string& unit, const std::string& doc);
  ParamSpec& add_string(const std::string& key, const std::string& default_value, const std::string& doc);
  ParamSpec& add_double_list(const std::string& key, std::vector<double> default_value, const std::string& unit,
                             const std::string& doc);
  ParamSpec& add_string_list(const std::string& key, std::vector<std::string> default_value, const std::string& doc);

  const std::string& service() const { return service_; }
  const std::string& summary() const { return summary_; }
  // Declaration order (the order of --help).
  const std::deque<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& key) const;
  // The declared key nearest to a misspelt one, "" if none is close.
  std::string closest_key(const std::string& key) const;

  // One row per key: key, type, default, range/enum, unit, doc.
  std::string help_table() const;

 private:
  ParamSpec& add(const std::string& key, Value default_value, const std::string& unit, const std::string& doc);

  std::string service_;
  std::string summary_;
  std::deque<ParamSpec> specs_;  // deque: references returned by add_* stay valid
};

}  // namespace curvetrack::config
