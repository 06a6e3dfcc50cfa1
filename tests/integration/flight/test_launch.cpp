// Issue 5 test 6 and the launcher's contract: a bad launch YAML or params file -> a clear error,
// non-zero exit, nothing left running; output prefixed; signals forwarded; exit_with; dry run.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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
      {first + "  - name: second\n    executable: /bin/true\n    params_files: [missing.yaml]\n", "services[1].params_files[0]: no such file"},
      {first + "  - name: first\n    executable: /bin/true\n", "duplicate service name"},
      {first + "  - name: second\n    executable: /bin/true\n    required: maybe\n", "services[1].required"},
      {first + "  - name: second\n    executable: /bin/true\n    host: far.away\n", "only host: local"},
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
