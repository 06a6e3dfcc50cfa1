// deploy/experiments/paper/run.py --quick: phase 1 trains (a few iterations), phase 2 flies the five
// controllers, phase 3 learns from flight, phase 4 sweeps, the report gets one row per controller, and
// the learned policy never commands outside the box. Also: a bad argument is refused with exit 2 before anything
// starts.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <regex>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kRunScript = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/experiments/paper/run.py";

std::vector<std::string> split_csv_line(const std::string& line)
{
  // metrics.csv quotes text fields that need it; labels and numbers here never contain commas.
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      fields.push_back(field);
      field.clear();
    } else field += c;
  }
  fields.push_back(field);
  return fields;
}

// label -> (column -> value)
std::map<std::string, std::map<std::string, std::string>> read_metrics(const std::string& file)
{
  std::ifstream in(file);
  std::string line;
  std::map<std::string, std::map<std::string, std::string>> rows;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> header = split_csv_line(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv_line(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows[row["label"]] = row;
  }
  return rows;
}

bool all_built()
{
  for (const char* exe : {"curvetrack-planner", "curvetrack-sim", "curvetrack-estimator", "curvetrack-controller",
                          "curvetrack-learner", "curvetrack-recorder", "curvetrack-report"})
    if (::access(bin(exe).c_str(), X_OK) != 0) return false;
  return true;
}

}  // namespace

TEST(PaperExperiment, QuickRunReportsFiveControllersLearnsFromFlightSweepsAndStaysInTheBox)
{
  if (!all_built()) GTEST_SKIP() << "an executable of the experiment is not built";
  const std::string out = curvetrack::test::make_temp_dir("experiment");
  ChildProcess run({"/usr/bin/env", "python3", kRunScript, "--quick", "--out", out},
                   {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
  const auto rc = run.wait_for_exit(170s);
  ASSERT_TRUE(rc.has_value()) << run.describe();
  ASSERT_EQ(*rc, 0) << run.describe();

  // Progress: one line per phase start/end and per controller.
  const std::string log = run.output();
  EXPECT_NE(log.find("phase 1 (learning"), std::string::npos) << log;
  EXPECT_NE(log.find("phase 1 done"), std::string::npos) << log;
  EXPECT_NE(log.find("learner: iteration"), std::string::npos) << log;
  for (const char* kind : {"irl ", "plos", "nlgl", "bs  ", "npfg"})
    EXPECT_NE(log.find(std::string("[experiment]   ") + kind + " flown"), std::string::npos) << kind << "\n" << log;
  EXPECT_NE(log.find("phase 3 done"), std::string::npos) << log;
  EXPECT_NE(log.find("[sweep] 10/10 flights"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/report/sweep_progress/sweep.csv"));
  EXPECT_NE(log.find("phase 4 done"), std::string::npos) << log;
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/flight_policy.yaml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/report/sweep/sweep.csv"));

  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/trained_policy.yaml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/training.mcap"));
  for (const char* kind : {"irl", "plos", "nlgl", "bs", "npfg"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + kind + ".mcap")) << kind;
  ASSERT_TRUE(std::filesystem::is_regular_file(out + "/report/report.md"));
  ASSERT_TRUE(std::filesystem::is_regular_file(out + "/report/README.md"));
  std::ifstream readme(out + "/report/README.md");
  std::stringstream readme_text;
  readme_text << readme.rdbuf();
  EXPECT_NE(readme_text.str().find("QUICK"), std::string::npos) << "a quick run must say so";

  const auto rows = read_metrics(out + "/report/metrics.csv");
  ASSERT_EQ(rows.size(), 5u) << "one row per controller (the training run has no flight row)";
  for (const char* kind : {"irl", "plos", "nlgl", "bs", "npfg"}) {
    ASSERT_EQ(rows.count(kind), 1u) << kind;
    EXPECT_GT(std::stoul(rows.at(kind).at("commands")), 0u) << kind;
    EXPECT_EQ(rows.at(kind).at("controller"), kind);
  }
  EXPECT_EQ(rows.at("irl").at("commands_outside_box"), "0");
  EXPECT_EQ(rows.at("irl").at("sim_clipped_commands"), "0");
  std::filesystem::remove_all(out);
}

// Ctrl-C (SIGINT to the foreground process group) during phase 2: exit 130, every service the launcher
// started (their pids are in the phase logs) is gone.
TEST(PaperExperiment, CtrlCStopsEveryServiceAndExits130)
{
  if (!all_built()) GTEST_SKIP() << "an executable of the experiment is not built";
  const std::string out = curvetrack::test::make_temp_dir("experiment_sigint");
  ChildProcess run({"/usr/bin/env", "python3", kRunScript, "--quick", "--out", out},
                   {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
  ASSERT_TRUE(run.wait_for_output("phase 2 (evaluation", 90s)) << run.describe();
  run.signal(SIGINT);
  const auto rc = run.wait_for_exit(60s);
  ASSERT_TRUE(rc.has_value()) << run.describe();
  EXPECT_EQ(*rc, 130) << run.describe();
  EXPECT_NE(run.output().find("stopped on SIGINT"), std::string::npos) << run.describe();
  const std::regex started(R"(\[launch\] started (\S+) \(pid (\d+)\))");
  std::size_t services = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out + "/logs")) {
    if (entry.path().extension() != ".log") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, started)) continue;
      ++services;
      const pid_t pid = static_cast<pid_t>(std::stol(m[2]));
      EXPECT_NE(::kill(pid, 0), 0) << m[1] << " (pid " << pid << ") still runs";
    }
  }
  EXPECT_GE(services, 5u) << "phase 1 started five services";
  std::filesystem::remove_all(out);
}

TEST(PaperExperiment, BadArgumentIsRefusedWithExit2)
{
  ChildProcess run({"/usr/bin/env", "python3", kRunScript, "--policy", "/no/such/policy.yaml"},
                   {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
  const auto rc = run.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << run.describe();
  EXPECT_EQ(*rc, 2) << run.describe();
  if (all_built()) {
    EXPECT_NE(run.errors().find("--policy /no/such/policy.yaml: no such file"), std::string::npos) << run.describe();
  }
}

TEST(PaperExperiment, BadWindOrSeedIsRefusedWithExit2NamingTheOption)
{
  if (!all_built()) GTEST_SKIP() << "an executable of the experiment is not built";
  for (const auto& [option, value, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--wind", "3", "--wind 3: expected two finite numbers"},
           {"--wind", "3,x", "--wind 3,x: expected two finite numbers"},
           {"--seed", "-1", "--seed -1: expected a non-negative integer"}}) {
    ChildProcess run({"/usr/bin/env", "python3", kRunScript, option, value},
                     {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
    const auto rc = run.wait_for_exit(30s);
    ASSERT_TRUE(rc.has_value()) << run.describe();
    EXPECT_EQ(*rc, 2) << run.describe();
    EXPECT_NE(run.errors().find(message), std::string::npos) << run.describe();
  }
}
