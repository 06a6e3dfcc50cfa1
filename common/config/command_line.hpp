// The command line every service and tool shares, parsed before any DDS entity exists:
//
//   --ns NS                 namespace (default "/"; "uav1" means "/uav1")
//   --name NAME             node name (default: the schema's service name)
//   --params-file FILE      ROS 2 params file; repeatable, later files override earlier ones
//   -p KEY:=VALUE           override (also --param); YAML-typed value; applied after all files
//   --dds-profile FILE      Fast DDS XML profile (checked to exist; applied by the DDS layer)
//   --security KEYSTORE     DDS Security with the keystore's enclave of this node (dds/security.hpp)
//   --enclave NAME          that enclave, if not the node's fully qualified name
//   --help, -h              usage, flags and the parameter table, exit 0
//   --check                 check the parameters and what the service loads before it starts
//                           (exit_if_checked), print them as a params file, exit 0; start nothing
// plus the service's own flags (CommandLine). ROS 2 spellings are accepted too: --ros-args and
// "--" are skipped, -r __ns:=NS and -r __node:=NAME set the namespace and name.
//
// A service's main:
//   struct ControllerParams { ...; static config::Schema schema(); static ControllerParams from(const
//   config::ParameterSet&); }; int main(int argc, char** argv) {
//     auto [args, params] = config::parse_or_exit<ControllerParams>(argc, argv);  // exits 2 on bad input, 0 on --help
//     ... create the DDS node from args.ns / args.name / args.dds_profile ...
#pragma once

#include <cstddef>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "core/input_error.hpp"

namespace curvetrack::config {

// Service-specific flags. Targets are written by parse(); their values before parsing are the
// defaults shown in --help.
class CommandLine {
 public:
  // "--output FILE" or "--output=FILE".
  CommandLine& add_option(const std::string& flag, const std::string& metavar, const std::string& doc, std::string* target);
  // "--once": sets *target to true.
  CommandLine& add_switch(const std::string& flag, const std::string& doc, bool* target);
  // Bare arguments (e.g. a topic name for a CLI tool); without this they are errors.
  CommandLine& allow_positional(const std::string& metavar, const std::string& doc, std::vector<std::string>* target,
                                std::size_t min_count = 0,
                                std::size_t max_count = std::numeric_limits<std::size_t>::max());

  struct Flag {
    std::string flag;
    std::string metavar;  // "" for a switch
    std::string doc;
    std::string* value = nullptr;
    bool* enabled = nullptr;
  };
  const std::vector<Flag>& flags() const { return flags_; }
  const Flag* find(const std::string& flag) const;

  struct Positional {
    std::string metavar;
    std::string doc;
    std::vector<std::string>* target = nullptr;
    std::size_t min_count = 0;
    std::size_t max_count = 0;
  };
  const Positional* positional() const { return positional_ ? &*positional_ : nullptr; }

 private:
  std::vector<Flag> flags_;
  std::optional<Positional> positional_;
};

// What a process was started with.
struct Parameters {
  explicit Parameters(const Schema& schema) : name(schema.service()), values(schema) {}

  std::string ns = "/";
  std::string name;
  std::string dds_profile;  // "" when not given
  std::string security_keystore;  // --security KEYSTORE; "" when not given (no DDS Security)
  std::string security_enclave;   // --enclave NAME; "" = the node's fully qualified name
  std::vector<std::string> params_files;
  ParameterSet values;
  bool help = false;  // --help was given: nothing else was parsed or loaded
  bool check = false;  // --check was given: the main calls exit_if_checked() before it starts

  // "/uav1/controller": the node name params-file blocks are matched against.
  std::string node() const;
};

// Parses args (without the program name): files, then overrides; throws InputError
// (file "<command line>" for flag errors, key = the flag or parameter).
Parameters parse(const std::vector<std::string>& args, const Schema& schema, const CommandLine& extra = {});

// Usage, the common and service flags, and the parameter table.
std::string help_text(const std::string& program, const Schema& schema, const CommandLine& extra = {});

// Logs "<program>: error: <what>" (service/log.hpp) and exits with InputError::kExitCode.
[[noreturn]] void exit_with_input_error(const std::string& program, const InputError& e);

// parse() for main(): names the logger after the program and reads its level (log::init); prints
// --help to stdout and exits 0; logs an InputError (a bad CURVETRACK_LOG_LEVEL too) and exits 2.
Parameters parse_or_exit(int argc, const char* const* argv, const Schema& schema, const CommandLine& extra = {});

// --check: called by a main once everything it checks before DDS is loaded (parameters, cross-key
// rules, the files they name). If --check was given, prints the effective parameters as a params
// file for the node to stdout and exits 0; else returns.
void exit_if_checked(const Parameters& args);

// The typed-struct form: P has `static Schema schema()` and `static P from(const ParameterSet&)`
// (which may throw InputError for cross-key checks, e.g. via ParameterSet::error).
template <class P>
struct Parsed {
  Parameters args;
  P params;
};

template <class P>
Parsed<P> parse_or_exit(int argc, const char* const* argv, const CommandLine& extra = {})
{
  Parameters args = parse_or_exit(argc, argv, P::schema(), extra);
  try {
    P params = P::from(args.values);
    return Parsed<P>{std::move(args), std::move(params)};
  } catch (const InputError& e) {
    exit_with_input_error(argc > 0 ? argv[0] : "", e);
  }
}

// The same for a program with flags of its own that override parameters (the recorder's, the
// replay's): Flags has `CommandLine command_line()` (bound to its members) and
// `void apply(P&) const` (may throw InputError); a bad flag value exits 2 as a bad parameter does.
template <class P, class Flags>
Parsed<P> parse_or_exit(int argc, const char* const* argv, Flags& flags)
{
  Parsed<P> parsed = parse_or_exit<P>(argc, argv, flags.command_line());
  try {
    flags.apply(parsed.params);
  } catch (const InputError& e) {
    exit_with_input_error(argc > 0 ? argv[0] : "", e);
  }
  return parsed;
}

}  // namespace curvetrack::config
