#include "config/command_line.hpp"

#include <filesystem>
#include <sstream>

#include "config/params_file.hpp"
#include "names/names.hpp"
#include "service/log.hpp"

namespace curvetrack::config {
namespace {

bool is_reserved(const std::string& flag)
{
  static const std::vector<std::string> kReserved{
      "--ns",   "--name", "--params-file", "-p", "--param", "--dds-profile", "--security", "--enclave",
      "--help", "-h",     "--ros-args",    "--", "-r",      "--remap",       "--check"};
  for (const auto& r : kReserved)
    if (flag == r) return true;
  return false;
}

void check_flag_spelling(const std::string& flag)
{
  if (flag.size() < 2 || flag[0] != '-' || flag.find('=') != std::string::npos || flag.find(' ') != std::string::npos)
    throw std::logic_error("command line: bad flag '" + flag + "' (expected -x or --name)");
  if (is_reserved(flag)) throw std::logic_error("command line: flag '" + flag + "' is reserved for every service");
}

InputError cli_error(const std::string& key, const std::string& what) { return InputError(kCommandLine, key, 0, what); }

std::string program_name(const std::string& argv0)
{
  const std::string name = std::filesystem::path(argv0).filename().string();
  return name.empty() ? "curvetrack" : name;
}

}  // namespace

CommandLine& CommandLine::add_option(const std::string& flag, const std::string& metavar, const std::string& doc,
                                     std::string* target)
{
  check_flag_spelling(flag);
  if (find(flag)) throw std::logic_error("command line: flag '" + flag + "' added twice");
  if (!target) throw std::logic_error("command line: flag '" + flag + "' has no target");
  flags_.push_back(Flag{flag, metavar.empty() ? "VALUE" : metavar, doc, target, nullptr});
  return *this;
}

CommandLine& CommandLine::add_switch(const std::string& flag, const std::string& doc, bool* target)
{
  check_flag_spelling(flag);
  if (find(flag)) throw std::logic_error("command line: flag '" + flag + "' added twice");
  if (!target) throw std::logic_error("command line: flag '" + flag + "' has no target");
  flags_.push_back(Flag{flag, "", doc, nullptr, target});
  return *this;
}

CommandLine& CommandLine::allow_positional(const std::string& metavar, const std::string& doc,
                                           std::vector<std::string>* target, std::size_t min_count, std::size_t max_count)
{
  if (!target || min_count > max_count) throw std::logic_error("command line: bad positional declaration");
  positional_ = Positional{metavar, doc, target, min_count, max_count};
  return *this;
}

const CommandLine::Flag* CommandLine::find(const std::string& flag) const
{
  for (const auto& f : flags_)
    if (f.flag == flag) return &f;
  return nullptr;
}

std::string Parameters::node() const { return names::fully_qualified_node_name(ns, name); }

Parameters parse(const std::vector<std::string>& args, const Schema& schema, const CommandLine& extra)
{
  Parameters out(schema);
  for (const auto& a : args)
    if (a == "--help" || a == "-h") {
      out.help = true;
      return out;
    }

  std::vector<std::string> overrides;
  std::vector<std::string> positional;
  std::string ns = "/";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.empty() || arg[0] != '-' || arg == "-") {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--ros-args") continue;
    if (arg == "--") continue;  // ends a --ros-args section in ROS 2
    // "--flag=value" or "--flag value".
    std::string flag = arg;
    std::optional<std::string> inline_value;
    if (arg.rfind("--", 0) == 0) {
      if (const std::size_t eq = arg.find('='); eq != std::string::npos) {
        flag = arg.substr(0, eq);
        inline_value = arg.substr(eq + 1);
      }
    }
    auto take_value = [&](const std::string& metavar) -> std::string {
      if (inline_value) return *inline_value;
      if (i + 1 >= args.size()) throw cli_error(flag, flag + " needs a value (" + flag + " " + metavar + ")");
      return args[++i];
    };

    if (flag == "--ns") {
      ns = take_value("NS");
    } else if (flag == "--name") {
      out.name = take_value("NAME");
    } else if (flag == "--params-file") {
      out.params_files.push_back(take_value("FILE"));
    } else if (flag == "-p" || flag == "--param") {
      overrides.push_back(take_value("KEY:=VALUE"));
    } else if (flag == "--dds-profile") {
      out.dds_profile = take_value("FILE");
      std::error_code ec;
      if (!std::filesystem::is_regular_file(out.dds_profile, ec))
        throw InputError(out.dds_profile, "--dds-profile", 0, "Fast DDS profile file not found");
    } else if (flag == "--security") {
      out.security_keystore = take_value("KEYSTORE");
      std::error_code ec;
      if (!std::filesystem::is_directory(out.security_keystore, ec))
        throw InputError(out.security_keystore, "--security", 0,
                         "DDS Security keystore not found (make one with deploy/security/make-keystore.sh)");
    } else if (flag == "--check") {
      if (inline_value) throw cli_error(flag, "--check takes no value");
      out.check = true;
    } else if (flag == "--enclave") {
      out.security_enclave = take_value("NAME");
    } else if (flag == "-r" || flag == "--remap") {
      const std::string rule = take_value("FROM:=TO");
      if (rule.rfind("__ns:=", 0) == 0) ns = rule.substr(6);
      else if (rule.rfind("__node:=", 0) == 0) out.name = rule.substr(8);
      else if (rule.rfind("__name:=", 0) == 0) out.name = rule.substr(8);
      else throw cli_error(flag, "'" + rule + "': only __ns:=NS and __node:=NAME remappings are supported");
    } else if (const CommandLine::Flag* f = extra.find(flag)) {
      if (f->enabled) {
        if (inline_value) throw cli_error(flag, flag + " takes no value");
        *f->enabled = true;
      } else {
        *f->value = take_value(f->metavar);
      }
    } else {
      throw cli_error(arg, "unknown flag '" + arg + "'; see --help");
    }
  }

  try {
    out.ns = names::normalize_namespace(ns);
  } catch (const names::NameError& e) {
    throw cli_error("--ns", e.what());
  }
  if (auto why = names::node_name_error(out.name); !why.empty()) throw cli_error("--name", why);

  if (const CommandLine::Positional* p = extra.positional()) {
    if (positional.size() < p->min_count || positional.size() > p->max_count)
      throw cli_error(p->metavar, "expected " +
                                      (p->min_count == p->max_count ? std::to_string(p->min_count)
                                                                    : std::to_string(p->min_count) + " or more") +
                                      " " + p->metavar + " argument(s), got " + std::to_string(positional.size()));
    *p->target = positional;
  } else if (!positional.empty()) {
    throw cli_error(positional.front(), "unexpected argument '" + positional.front() + "'; see --help");
  }

  const std::string node = out.node();
  for (const auto& file : out.params_files) apply_params_file(file, node, out.values);
  for (const auto& assignment : overrides) apply_override(assignment, out.values);
  return out;
}

std::string help_text(const std::string& program, const Schema& schema, const CommandLine& extra)
{
  std::ostringstream out;
  out << "usage: " << program
      << " [--ns NS] [--name NAME] [--params-file FILE]... [-p KEY:=VALUE]... [--dds-profile FILE]"
         " [--security KEYSTORE [--enclave NAME]]";
  for (const auto& f : extra.flags()) out << " [" << f.flag << (f.metavar.empty() ? "" : " " + f.metavar) << "]";
  if (const auto* p = extra.positional()) out << " " << (p->min_count == 0 ? "[" + p->metavar + "...]" : p->metavar + "...");
  out << "\n";
  if (!schema.summary().empty()) out << "\n" << schema.summary() << "\n";

  std::vector<std::pair<std::string, std::string>> rows{
      {"--ns NS", "namespace (default /)"},
      {"--name NAME", "node name (default " + schema.service() + ")"},
      {"--params-file FILE", "ROS 2 params file; repeatable, later files win"},
      {"-p, --param KEY:=VALUE", "parameter override, applied after all files"},
      {"--dds-profile FILE", "Fast DDS XML profile"},
      {"--security KEYSTORE",
       "DDS Security: authenticate, check permissions, encrypt (deploy/security/make-keystore.sh)"},
      {"--enclave NAME", "the keystore's identity to use (default the node's name, e.g. /uav1/controller)"},
      {"--check", "check the parameters and the files they name, print them as a params file, exit (start nothing)"},
      {"-h, --help", "print this help and exit"}};
  for (const auto& f : extra.flags()) {
    std::string doc = f.doc;
    if (f.value && !f.value->empty()) doc += " (default " + *f.value + ")";
    rows.push_back({f.flag + (f.metavar.empty() ? "" : " " + f.metavar), doc});
  }
  if (const auto* p = extra.positional()) rows.push_back({p->metavar, p->doc});
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  out << "\noptions:\n";
  for (const auto& r : rows) out << "  " << r.first << std::string(width - r.first.size() + 2, ' ') << r.second << "\n";
  out << "\nparameters (" << schema.service() << ": ros__parameters: ... in a params file, or -p KEY:=VALUE):\n"
      << schema.help_table();
  return out.str();
}

void exit_if_checked(const Parameters& args)
{
  if (!args.check) return;
  std::cout << args.values.to_yaml(args.node()) << std::flush;
  std::exit(0);
}

void exit_with_input_error(const std::string& program, const InputError& e)
{
  if (!program.empty()) service::logger().set_program(program);
  service::log::error(e.what());
  std::exit(service::kExitBadInput);
}

Parameters parse_or_exit(int argc, const char* const* argv, const Schema& schema, const CommandLine& extra)
{
  const std::string program = argc > 0 ? argv[0] : "";
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  try {
    service::log::init(program.c_str());  // the program's name and CURVETRACK_LOG_LEVEL, before anything logs
    Parameters parsed = parse(args, schema, extra);
    if (parsed.help) {
      std::cout << help_text(program_name(program), schema, extra) << std::flush;
      std::exit(0);
    }
    return parsed;
  } catch (const InputError& e) {
    exit_with_input_error(program, e);
  }
}

}  // namespace curvetrack::config
