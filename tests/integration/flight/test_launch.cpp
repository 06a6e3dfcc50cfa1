// Issue 5 test 6 and the launcher's contract: a bad launch YAML or params file -> a clear error,
// non-zero exit, nothing left running; output prefixed; signals forwarded; exit_with; dry run.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "mcap/indexed_reader.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kLauncher = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/launch/curvetrack-launch";

struct LaunchDir {
  std::string dir = curvetrack::test::make_temp_dir("launch");
  ~LaunchDir() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text)
  {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  }
};

std::unique_ptr<ChildProcess> launch(std::vector<std::string> args)
{
  args.insert(args.begin(), kLauncher);
  return std::make_unique<ChildProcess>(std::move(args), std::map<std::string, std::string>{{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
}

bool pid_alive(const std::string& pid_file)
{
  std::ifstream in(pid_file);
  pid_t pid = 0;
  if (!(in >> pid) || pid <= 0) return false;
  return ::kill(pid, 0) == 0;
}

}  // namespace

TEST(Launch, BadYamlIsRefusedNamingTheFileAndKeyAndNothingStarts)
{
  LaunchDir d;
  const std::string marker = d.dir + "/started";
  const std::string first = "services:\n  - name: first\n    executable: /bin/sh\n    args: [-c, 'touch " + marker + "; sleep 30']\n";
  struct Case {
    std::string yaml;
    std::string expect;
  };
  const std::vector<Case> cases{
      {first + "  - name: second\n    executable: /bin/true\n    colour: red\n", "services[1].colour: unknown key"},
      {first + "  - name: second\n    executable: no-such-executable-xyz\n", "services[1].executable"},
      {first + "  - name: second\n    executable: /bin/true\n    params_files: [missing.yaml]\n",
       "services[1].params_files[0]: no such file"},
      {first + "  - name: first\n    executable: /bin/true\n", "duplicate service name"},
      {first + "  - name: second\n    executable: /bin/true\n    required: maybe\n", "services[1].required"},
      {first + "  - name: second\n    executable: /bin/true\n    host: far.away\n",
       "services[1].host: no such host 'far.away' (hosts: local)"},
      {"services: [\n", "not valid YAML"},
      {"grace_period: 1\n", "services"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = d.write("bad" + std::to_string(i) + ".yaml", cases[i].yaml);
    auto p = launch({file});
    const auto rc = p->wait_for_exit(20s);
    ASSERT_TRUE(rc.has_value()) << p->describe();
    EXPECT_EQ(*rc, 2) << p->describe();
    EXPECT_NE(p->errors().find(file), std::string::npos) << p->errors();
    EXPECT_NE(p->errors().find(cases[i].expect), std::string::npos) << "case " << i << ": " << p->errors();
    EXPECT_FALSE(std::filesystem::exists(marker)) << "case " << i << " started a service";
  }
}

TEST(Launch, BadParamsFileStopsEverythingWithNonZeroExit)
{
  if (::access(bin("curvetrack-planner").c_str(), X_OK) != 0) GTEST_SKIP() << "curvetrack-planner is not built";
  LaunchDir d;
  const std::string pid_file = d.dir + "/sleeper.pid";
  d.write("planner.yaml", "planner:\n  ros__parameters:\n    path_file: ../nowhere.yaml\n    no_such_key: 3\n");
  const std::string file = d.write("launch.yaml",
                                   "grace_period: 2\n"
                                   "services:\n"
                                   "  - name: sleeper\n    executable: /bin/sh\n    args: [-c, 'echo $$ > " + pid_file + "; exec sleep 60']\n"
                                   "  - name: planner\n    executable: curvetrack-planner\n    namespace: /uav1\n    params_files: [planner.yaml]\n    start_delay: 0.5\n");
  auto p = launch({file});
  const auto rc = p->wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 1) << p->describe();
  EXPECT_NE(p->errors().find("[planner] "), std::string::npos) << p->errors();
  EXPECT_NE(p->errors().find("no_such_key"), std::string::npos) << p->errors();
  EXPECT_NE(p->errors().find("required service planner failed"), std::string::npos) << p->errors();
  EXPECT_FALSE(pid_alive(pid_file)) << "the other service is still running";
}

TEST(Launch, PrefixesOutputAndExitWithEndsThePhase)
{
  LaunchDir d;
  const std::string pid_file = d.dir + "/sleeper.pid";
  const std::string file = d.write("launch.yaml",
                                   "environment: {GREETING: hello}\n"
                                   "services:\n"
                                   "  - name: sleeper\n    executable: /bin/sh\n    args: [-c, 'echo $$ > " + pid_file + "; exec sleep 60']\n"
                                   "  - name: talker\n    executable: /bin/sh\n    args: [-c, 'echo $GREETING from $PHASE; sleep 0.5']\n"
                                   "    environment: {PHASE: one}\n    exit_with: true\n");
  auto p = launch({file});
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 0) << p->describe();
  EXPECT_NE(p->output().find("[talker] hello from one"), std::string::npos) << p->output();
  EXPECT_FALSE(pid_alive(pid_file));
}

TEST(Launch, SigtermIsForwardedAndEverythingStops)
{
  LaunchDir d;
  const std::string pid_file = d.dir + "/sleeper.pid";
  const std::string file = d.write("launch.yaml",
                                   "grace_period: 1\n"
                                   "services:\n"
                                   "  - name: sleeper\n    executable: /bin/sh\n    args: [-c, 'echo $$ > " + pid_file + "; echo up; exec sleep 60']\n"
                                   "  - name: stubborn\n    executable: /bin/sh\n    args: [-c, 'trap \"\" TERM; echo up; while true; do sleep 0.1; done']\n");
  auto p = launch({file});
  ASSERT_TRUE(p->wait_for_output("[stubborn] up", 20s)) << p->describe();
  ASSERT_TRUE(p->wait_for_output("[sleeper] up", 20s)) << p->describe();
  ::kill(p->pid(), SIGTERM);  // the launcher only, as a supervisor would
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value()) << p->describe();
  EXPECT_EQ(*rc, 128 + SIGTERM) << p->describe();
  EXPECT_NE(p->errors().find("stubborn did not stop"), std::string::npos) << p->errors();  // SIGKILL after the grace period
  EXPECT_FALSE(pid_alive(pid_file));
}

TEST(Launch, DryRunPrintsTheCommandsAndStartsNothing)
{
  LaunchDir d;
  const std::string marker = d.dir + "/started";
  d.write("p.yaml", "x:\n  ros__parameters: {}\n");
  const std::string file = d.write("launch.yaml",
                                   "services:\n  - name: one\n    executable: /bin/touch\n    namespace: /uav1\n    params_files: [p.yaml]\n"
                                   "    parameters: {kind: bs, rate: 50, use_sim_time: true}\n    args: [" + marker + "]\n");
  auto p = launch({"--dry-run", file});
  const auto rc = p->wait_for_exit(20s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 0) << p->describe();
  EXPECT_NE(p->output().find("one: /bin/touch --ns /uav1 --params-file " + d.dir + "/p.yaml -p kind:=bs -p rate:=50 -p use_sim_time:=true"),
            std::string::npos)
      << p->output();
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(Launch, DeclaredArgumentsAreSetOnTheCommandLineAndListedByHelp)
{
  LaunchDir d;
  const std::string file = d.write(
      "args.yaml",
      "arguments:\n"
      "  kind: {default: irl, choices: [irl, plos, nlgl, bs], doc: controller law}\n"
      "  policy: {default: \"$(repo)/deploy/policies/default.yaml\", doc: the policy}\n"
      "  rate: {default: 50, doc: a number}\n"
      "  out: {doc: required}\n"
      "  home: {default: \"$(env CURVETRACK_NO_SUCH_VARIABLE fallback)\"}\n"
      "grace_period: $(arg rate)\n"
      "services:\n"
      "  - name: one\n    if: $(arg kind) == irl\n    executable: /bin/true\n"
      "    parameters: {kind: $(arg kind), policy_file: \"$(arg policy)\", rate: $(arg rate), home: $(arg home)}\n"
      "    args: [$(arg out)]\n"
      "  - name: one\n    unless: $(arg kind) == irl\n    executable: /bin/true\n"
      "    parameters: {kind: $(arg kind), policy_file: \"\"}\n");
  const std::string repo = std::filesystem::canonical(CURVETRACK_SOURCE_DIR).string();
  {
    auto p = launch({file, "--help"});
    ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
    const std::string out = p->output();
    EXPECT_NE(out.find("kind    controller law (default irl; one of irl, plos, nlgl, bs)"), std::string::npos) << out;
    EXPECT_NE(out.find("policy  the policy (default " + repo + "/deploy/policies/default.yaml)"), std::string::npos)
        << out;
    EXPECT_NE(out.find("out     required (required)"), std::string::npos) << out;
  }
  {
    auto p = launch({"--dry-run", file, "out:=/tmp/x"});
    ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
    EXPECT_NE(p->output().find("one: /bin/true -p kind:=irl -p policy_file:=" + repo +
                               "/deploy/policies/default.yaml -p rate:=50 "
                               "-p home:=fallback /tmp/x"),
              std::string::npos)
        << p->output();
  }
  {
    // The other service with kind:=bs; an empty string is passed as one.
    auto p = launch({"--dry-run", file, "kind:=bs", "out:=/tmp/x"});
    ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
    EXPECT_NE(p->output().find("one: /bin/true -p kind:=bs -p 'policy_file:=\"\"'"), std::string::npos) << p->output();
    EXPECT_EQ(p->output().find("rate:=50"), std::string::npos) << p->output();
  }
  struct Bad {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Bad> bad{
      {{file, "knd:=bs", "out:=x"}, "declares no argument 'knd' (did you mean 'kind'?)"},
      {{file, "kind:=pid", "out:=x"}, "kind: 'pid' is not one of irl, plos, nlgl, bs"},
      {{file}, "needs the argument out:=VALUE"},
      {{file, "kind=bs", "out:=x"}, "expected NAME:=VALUE (write kind:=bs)"},
      {{file, "out:=x", "out:=y"}, "out: given twice"},
  };
  for (const auto& b : bad) {
    auto p = launch(b.args);
    EXPECT_EQ(p->wait_for_exit(20s), std::optional<int>(2)) << p->describe();
    EXPECT_NE(p->errors().find(b.expect), std::string::npos) << p->errors();
  }
}

TEST(Launch, ACopiedLaunchFileStillFindsItsFilesAndALinkedOneResolvesAtItsTarget)
{
  LaunchDir d;
  const std::string repo = std::filesystem::canonical(CURVETRACK_SOURCE_DIR).string();
  // A copy of each shipped launch file, elsewhere: its files are anchored at $(repo).
  for (const auto& shipped : std::filesystem::directory_iterator(repo + "/deploy/launch")) {
    if (shipped.path().extension() != ".yaml") continue;
    const std::string copied = d.dir + "/my_" + shipped.path().filename().string();
    std::filesystem::copy_file(shipped.path(), copied);
    auto copy = launch({"--dry-run", copied});
    ASSERT_EQ(copy->wait_for_exit(20s), std::optional<int>(0)) << shipped.path() << "\n" << copy->describe();
    EXPECT_NE(copy->output().find("--params-file " + repo + "/deploy/params/"), std::string::npos) << copy->output();
  }
  std::filesystem::copy_file(repo + "/deploy/launch/fly_fixed_wing.yaml", d.dir + "/my_flight.yaml");
  auto copy = launch({"--dry-run", d.dir + "/my_flight.yaml", "kind:=nlgl"});
  ASSERT_EQ(copy->wait_for_exit(20s), std::optional<int>(0)) << copy->describe();
  EXPECT_NE(copy->output().find("--params-file " + repo + "/deploy/params/airframe_hil.yaml"), std::string::npos)
      << copy->output();
  // Relative files are relative to the launch file's real folder: a symbolic link elsewhere works.
  std::filesystem::create_directories(d.dir + "/real/params");
  d.write("real/params/p.yaml", "x:\n  ros__parameters: {}\n");
  d.write("real/launch.yaml",
          "services:\n  - name: one\n    executable: /bin/true\n    params_files: [params/p.yaml]\n");
  std::filesystem::create_directories(d.dir + "/elsewhere");
  std::filesystem::create_symlink(d.dir + "/real/launch.yaml", d.dir + "/elsewhere/link.yaml");
  auto link = launch({"--dry-run", d.dir + "/elsewhere/link.yaml"});
  ASSERT_EQ(link->wait_for_exit(20s), std::optional<int>(0)) << link->describe();
  EXPECT_NE(link->output().find("--params-file " + std::filesystem::canonical(d.dir).string() + "/real/params/p.yaml"),
            std::string::npos)
      << link->output();
}

TEST(Launch, SelfPrefixedLinesAreNotPrefixedTwiceAndSummariesComeLast)
{
  LaunchDir d;
  const std::string file =
      d.write("launch.yaml",
              "services:\n"
              "  - name: recorder\n    executable: /bin/sh\n"
              "    args: [-c, 'echo \"[recorder] writing x\"; echo \"tool: summary: all good\"; sleep 0.3']\n"
              "    exit_with: true\n");
  auto p = launch({file});
  ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
  const std::string out = p->output();
  EXPECT_NE(out.find("[recorder] writing x\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("[recorder] [recorder]"), std::string::npos) << out;
  const std::string last = "[launch] summary (recorder): all good\n";
  ASSERT_GE(out.size(), last.size());
  EXPECT_EQ(out.substr(out.size() - last.size()), last) << out;
}

// The example flight with each documented override: every controller kind flies, and the run
// ends with the sim's one-line summary.
TEST(Launch, TheExampleFlightFliesEveryKindAndEndsWithItsSummary)
{
  for (const char* exe : {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim"})
    if (::access(bin(exe).c_str(), X_OK) != 0) GTEST_SKIP() << exe << " is not built";
  const std::string example = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/launch/fly_fixed_wing.yaml";
  const std::vector<std::vector<std::string>> overrides{
      {}, {"kind:=plos"}, {"kind:=nlgl"}, {"kind:=bs"}, {"kind:=npfg"}, {"policy:="}, {"heading_source:=course"}};
  const std::regex summary(
      R"(\[launch\] summary \(sim\): /uav1: 150 steps \(3\.0 s\), y_e RMSE [0-9.]+ m \([0-9.a-z/ ]+ after 20 s\), )"
      R"(min z [0-9.]+ m, 0 commands outside the box, not crashed\n$)");
  for (const auto& o : overrides) {
    std::vector<std::string> args{example, "duration:=3"};
    args.insert(args.end(), o.begin(), o.end());
    auto p = launch(args);
    const auto rc = p->wait_for_exit(60s);
    const std::string what = o.empty() ? "(defaults)" : o.front();
    ASSERT_EQ(rc, std::optional<int>(0)) << what << "\n" << p->describe();
    EXPECT_TRUE(std::regex_search(p->output(), summary)) << what << "\n" << p->output();
    EXPECT_EQ(p->errors().find("error"), std::string::npos) << what << "\n" << p->errors();
  }
}

TEST(Launch, TheExampleFlightRecordsFromItsFirstStep)
{
  for (const char* exe :
       {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim", "curvetrack-recorder"})
    if (::access(bin(exe).c_str(), X_OK) != 0) GTEST_SKIP() << exe << " is not built";
  LaunchDir d;
  const std::string file = d.dir + "/flight.mcap";
  auto p = launch(
      {std::string(CURVETRACK_SOURCE_DIR) + "/deploy/launch/fly_fixed_wing.yaml", "duration:=3", "record:=" + file});
  ASSERT_EQ(p->wait_for_exit(60s), std::optional<int>(0)) << p->describe();
  std::map<std::string, std::size_t> count;
  curvetrack::mcap::IndexedReader reader(file);
  reader.for_each_message(
      [&](const curvetrack::mcap::Message&, const curvetrack::mcap::Channel& c) { ++count[c.topic]; });
  EXPECT_EQ(count["/uav1/sim/truth"], 150u) << p->output();
  EXPECT_EQ(count["/uav1/state"], 150u);
  EXPECT_EQ(count["/uav1/mission/path"], 1u);
  EXPECT_EQ(count["/uav1/learning/samples"], 0u);
}
