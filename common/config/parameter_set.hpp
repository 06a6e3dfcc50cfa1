// The effective, validated parameters of one service: every schema key has a value (its default
// until a params file or a -p override sets it) and remembers where that value came from, so a
// service's own cross-key checks can still name the file and line:
//
//   if (p.get_double("v_max") <= p.get_double("v_min")) throw p.error("v_max", "must be > v_min");
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/schema.hpp"
#include "config/value.hpp"
#include "core/input_error.hpp"

namespace curvetrack::config {

// Where a value was set: file "" = the schema default; "<command line>" = a -p override.
struct Origin {
  std::string file;
  int line = 0;  // 1-based, 0 when unknown
};

inline constexpr const char* kCommandLine = "<command line>";

class ParameterSet {
 public:
  explicit ParameterSet(Schema schema);

  // Validates v against the key's spec (an int is accepted for a double); throws InputError
  // naming origin.file, the key and origin.line for an unknown key, a wrong type or a violated
  // constraint.
  void set(const std::string& key, Value v, const Origin& origin);

  // Typed reads. Asking for an undeclared key or the wrong type is a programming error:
  // std::logic_error.
  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<double>& get_double_list(const std::string& key) const;
  const std::vector<std::string>& get_string_list(const std::string& key) const;

  // A string parameter naming a file: a relative path set in a params file is taken relative to
  // that file's folder (so a params file can point at its neighbours); one from the command line
  // or the default stays relative to the working directory. "" stays "".
  std::string get_path(const std::string& key) const;

  const Value& value(const std::string& key) const;
  const Origin& origin(const std::string& key) const;
  bool is_default(const std::string& key) const { return origin(key).file.empty(); }

  // An InputError about key, located where its value came from (for cross-key checks).
  InputError error(const std::string& key, const std::string& what) const;

  const Schema& schema() const { return *schema_; }

  // The effective parameters as a ROS 2 params file for `node` (e.g. "/uav1/controller"),
  // each line commented with its origin: for logs and for reproducing a run.
  std::string to_yaml(const std::string& node) const;

 private:
  struct Entry {
    Value value;
    Origin origin;
  };
  const Entry& entry(const std::string& key) const;
  template <class T>
  const T& typed(const std::string& key, ParamType type) const;

  std::shared_ptr<const Schema> schema_;
  std::map<std::string, Entry> entries_;
};

}  // namespace curvetrack::config
