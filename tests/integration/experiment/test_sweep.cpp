// deploy/experiments/sweep/run.py: bad option values exit 2 and name the option before any flight; a
// two-condition sweep writes one CSV row per (controller, condition) with every column, and a report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kSweep = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/experiments/sweep/run.py";

std::vector<std::string> split(const std::string& line, char sep)
{
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool built() { return ::access(bin("curvetrack-offline").c_str(), X_OK) == 0; }

ChildProcess sweep(std::vector<std::string> args)
{
  std::vector<std::string> argv{"/usr/bin/env", "python3", kSweep};
  argv.insert(argv.end(), args.begin(), args.end());
  return ChildProcess(argv, {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
}

}  // namespace

TEST(Sweep, BadOptionValuesExit2AndNameTheOption)
{
  if (!built()) GTEST_SKIP() << "curvetrack-offline is not built";
  const std::string out = curvetrack::test::make_temp_dir("sweep_bad");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--controllers", "irl,pid"}, "--controllers: unknown controller 'pid'"},
      {{"--winds", "3;0,0"}, "--winds: expected 2 numbers"},
      {{"--winds", "3,x"}, "--winds: expected comma-separated numbers"},
      {{"--policy", out + "/no_such_policy.yaml"}, "--policy: no such file"},
      {{"--gusts", "strong"}, "--gusts: expected none, light or moderate"},
      {{"--seeds", "1,-2"}, "--seeds: a seed must be >= 0"},
      {{"--starts", "30"}, "--starts: expected 2 numbers"},
      {{"--bin-dir", out}, "--bin-dir: no curvetrack-offline"},
      {{"--duration", "10"}, "--duration: must be more than 20 s"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> argv{"--out", out + "/run"};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess run = sweep(argv);
    const auto rc = run.wait_for_exit(30s);
    ASSERT_TRUE(rc.has_value()) << run.describe();
    EXPECT_EQ(*rc, 2) << run.describe();
    EXPECT_NE(run.errors().find(message), std::string::npos) << message << "\n" << run.describe();
    EXPECT_FALSE(std::filesystem::exists(out + "/run/sweep.csv")) << "nothing is flown on bad input";
  }
  std::filesystem::remove_all(out);
}

TEST(Sweep, TwoConditionsWriteEveryColumnForEveryControllerAndAReport)
{
  if (!built()) GTEST_SKIP() << "curvetrack-offline is not built";
  const std::string out = curvetrack::test::make_temp_dir("sweep");
  ChildProcess run = sweep({"--out", out, "--controllers", "irl,plos,npfg", "--winds", "0,0;0,3", "--gusts", "light",
                            "--seeds", "4", "--duration", "40", "--jobs", "2", "--no-figures"});
  const auto rc = run.wait_for_exit(170s);
  ASSERT_TRUE(rc.has_value()) << run.describe();
  ASSERT_EQ(*rc, 0) << run.describe();
  EXPECT_NE(run.output().find("6/6 flights"), std::string::npos) << run.describe();

  std::ifstream csv(out + "/sweep.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::vector<std::string> header = split(line, ',');
  for (const char* column : {"controller", "wind_e", "wind_n", "gusts", "seed", "y_e_rmse_20", "psi_e_rmse_20",
                             "max_abs_y_e_20", "path_distance_rmse_20", "x_e_rmse_20", "u_w_saturated_fraction_20",
                             "u_w_total_variation_per_s", "cost_J", "commands_outside_box", "converge_time"})
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column << " missing in " << line;
  std::set<std::string> flown;
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = split(line, ',');
    ASSERT_EQ(f.size(), header.size()) << line;
    flown.insert(f[column["controller"]] + " " + f[column["wind_e"]] + "," + f[column["wind_n"]]);
    EXPECT_EQ(f[column["gusts"]], "light");
    EXPECT_EQ(f[column["seed"]], "4");
    EXPECT_EQ(f[column["commands_outside_box"]], "0") << line;
    const double y = std::stod(f[column["y_e_rmse_20"]]);
    EXPECT_TRUE(y > 0.0 && y < 50.0) << line;  // a flight, not a default
    EXPECT_GT(std::stod(f[column["cost_J"]]), 0.0) << line;
  }
  EXPECT_EQ(flown, (std::set<std::string>{"irl 0.0,0.0", "irl 0.0,3.0", "plos 0.0,0.0", "plos 0.0,3.0", "npfg 0.0,0.0",
                                          "npfg 0.0,3.0"}));
  const std::string report = read_file(out + "/report.md");
  EXPECT_NE(report.find("| wind [m/s] | irl | plos | npfg |"), std::string::npos) << report;
  EXPECT_NE(read_file(out + "/README.md").find("--winds"), std::string::npos);
  std::filesystem::remove_all(out);
}
