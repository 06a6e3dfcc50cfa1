// Issue 14 point 6: every documented knob of every shipped launch file works, for every value.
// Documented: each declared argument's choices, and every NAME:=VALUE of a
// `deploy/curvetrack-launch deploy/launch/F.yaml ...` command in the launch files' own comments,
// README.md and docs/. Works: the launcher takes it (--dry-run exits 0), and every curvetrack
// service it would start takes its parameters and the files they name: the printed command, run
// with --check, exits 0. (`kind:=plos` once made the controller refuse its shipped params file.)
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "support/process.hpp"

using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kRepo = CURVETRACK_SOURCE_DIR;

std::string in_repo(const std::string& relative) { return (fs::path(kRepo) / relative).string(); }

struct Knobs {
  std::string file;                    // deploy/launch/F.yaml
  std::vector<std::string> overrides;  // NAME:=VALUE
  std::string source;                  // where it is documented
};

std::string read(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string describe(const Knobs& k)
{
  std::string out = k.file;
  for (const auto& o : k.overrides) out += " " + o;
  return out + " (" + k.source + ")";
}

std::vector<Knobs> documented_knobs()
{
  std::vector<Knobs> out;
  std::vector<std::string> texts{"README.md"};
  for (const auto& e : fs::directory_iterator(kRepo + "/docs"))
    if (e.path().extension() == ".md") texts.push_back("docs/" + e.path().filename().string());
  std::vector<std::string> launch_files;
  for (const auto& e : fs::directory_iterator(kRepo + "/deploy/launch"))
    if (e.path().extension() == ".yaml") launch_files.push_back("deploy/launch/" + e.path().filename().string());
  texts.insert(texts.end(), launch_files.begin(), launch_files.end());

  // Every choice of every argument, one at a time.
  for (const std::string& file : launch_files) {
    const YAML::Node args = YAML::LoadFile(in_repo(file))["arguments"];
    out.push_back({file, {}, file + ": the defaults"});
    if (!args) continue;
    for (const auto& a : args)
      if (a.second["choices"])
        for (const auto& choice : a.second["choices"])
          out.push_back({file, {a.first.as<std::string>() + ":=" + choice.as<std::string>()}, file + ": choices"});
  }
  // The command lines the texts show (continuation lines joined).
  const std::regex command(
      R"(curvetrack-launch\s+(deploy/launch/[A-Za-z0-9_]+\.yaml)((\s+[A-Za-z_][A-Za-z0-9_]*:=\S+)*))");
  const std::regex override_re(R"([A-Za-z_][A-Za-z0-9_]*:=\S+)");
  for (const std::string& text : texts) {
    std::string joined = std::regex_replace(read(in_repo(text)), std::regex(R"(\\\n\s*(#\s*)?)"), " ");
    for (std::sregex_iterator it(joined.begin(), joined.end(), command), end; it != end; ++it) {
      Knobs k{(*it)[1].str(), {}, text};
      const std::string list = (*it)[2].str();
      for (std::sregex_iterator o(list.begin(), list.end(), override_re); o != end; ++o)
        k.overrides.push_back(o->str());
      if (!k.overrides.empty()) out.push_back(k);
    }
  }
  return out;
}

// A file a documented value names that a user would bring (my_policy.yaml): a copy of the file the
// argument's default names, in the working directory.
void provide_user_files(const Knobs& k, const std::string& dir)
{
  const YAML::Node args = YAML::LoadFile(in_repo(k.file))["arguments"];
  for (const std::string& o : k.overrides) {
    const std::string name = o.substr(0, o.find(":=")), value = o.substr(o.find(":=") + 2);
    if (value.size() < 5 || value.compare(value.size() - 5, 5, ".yaml") != 0) continue;
    if (fs::path(value).is_absolute() || fs::exists(in_repo(value)) || !args || !args[name]) continue;
    std::string def = args[name]["default"].as<std::string>("");
    def = std::regex_replace(def, std::regex(R"(\$\(repo\))"), kRepo);
    if (fs::is_regular_file(def)) fs::copy_file(def, fs::path(dir) / value, fs::copy_options::overwrite_existing);
  }
}

std::string shell_quote(const std::string& s) { return "'" + std::regex_replace(s, std::regex("'"), "'\\''") + "'"; }

}  // namespace

TEST(LaunchKnobs, EveryDocumentedOverrideOfEveryLaunchFileStartsServicesThatAcceptTheirParameters)
{
  for (const char* exe : {"curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-estimator"})
    if (!fs::exists(curvetrack::test::bin(exe))) GTEST_SKIP() << exe << " is not built";
  const std::vector<Knobs> knobs = documented_knobs();
  std::set<std::string> files;
  for (const Knobs& k : knobs) files.insert(k.file);
  ASSERT_GE(files.size(), 5u);  // every shipped launch file
  ASSERT_GE(knobs.size(), 20u);
  const std::string bin_dir = fs::canonical(CURVETRACK_BIN_DIR).string();
  std::size_t checked = 0;
  for (const Knobs& k : knobs) {
    SCOPED_TRACE(describe(k));
    const std::string dir = curvetrack::test::make_temp_dir("launch-knobs");
    provide_user_files(k, dir);
    std::string cmd = "cd " + shell_quote(dir) + " && " + shell_quote(kRepo + "/deploy/launch/curvetrack-launch") +
                      " --dry-run " + shell_quote(in_repo(k.file));
    for (const auto& o : k.overrides) cmd += " " + shell_quote(o);
    ChildProcess dry({"/bin/sh", "-c", cmd}, {{"CURVETRACK_BIN_DIR", bin_dir}});
    const auto rc = dry.wait_for_exit(60s);
    ASSERT_EQ(rc, std::optional<int>(0)) << dry.describe();
    // "label (flags): [ENV=V ...] [ip netns exec NS] /bin/curvetrack-X args...": a service of ours.
    std::istringstream lines(dry.output());
    std::size_t services = 0;
    for (std::string line; std::getline(lines, line);) {
      const std::size_t at = line.find(bin_dir + "/curvetrack-");
      if (at == std::string::npos || line.rfind("netns_setup", 0) == 0 || line.rfind("copy to", 0) == 0) continue;
      const std::size_t colon = line.find(": ");
      ASSERT_NE(colon, std::string::npos) << line;
      std::string service = line.substr(colon + 2);
      service = std::regex_replace(service, std::regex(R"(ip netns exec \S+ )"), "");
      ChildProcess check({"/bin/sh", "-c", "cd " + shell_quote(dir) + " && " + service + " --check"});
      const auto check_rc = check.wait_for_exit(30s);
      EXPECT_EQ(check_rc, std::optional<int>(0)) << line << "\n" << check.describe();
      ++services;
    }
    EXPECT_GE(services, 2u) << dry.output();
    checked += services;
    fs::remove_all(dir);
  }
  std::cout << "[ figures ] " << knobs.size() << " documented knob sets of " << files.size() << " launch files, "
            << checked << " service command lines checked\n";
}
