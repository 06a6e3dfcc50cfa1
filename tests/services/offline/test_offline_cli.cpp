// curvetrack-offline's commands, run in-process through run_offline (same code as the executable).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "learning/policy_file.hpp"
#include "offline_commands.hpp"

namespace curvetrack::offline {
namespace {

const std::string kSource = CURVETRACK_SOURCE_DIR;
const std::string kTrainingPath = kSource + "/deploy/paths/training.yaml";
const std::string kHilPath = kSource + "/deploy/paths/hil.yaml";

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(std::vector<std::string> args)
{
  args.insert(args.begin(), "curvetrack-offline");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const int code = run_offline(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/method_offline_" + name; }

TEST(OfflineEpisode, WritesTheExactCsvHeaderAndOneRowPerStep)
{
  const std::string csv = temp("run.csv");
  const CliRun r = run({"episode", "--path", kTrainingPath, "--controller", "irl", "--weights", "0.329,0.002,0.574,0.102,0.074,0.120,0.100,0.103,3.204",
                     "--e0", "10,-20,0.5", "--s0", "100", "--vd", "19", "--box", "14,24,0.6", "--dt", "0.02", "--duration", "2", "--out", csv});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,psi,s,x_d,y_d,psi_d,kappa_d,x_e,y_e,psi_e,u_v,u_w,cost");
  int rows = 0;
  std::string line, first;
  while (std::getline(in, line)) {
    if (rows == 0) first = line;
    ++rows;
  }
  EXPECT_EQ(rows, 100);
  // First row: t = 0, s = s0, the initial error as given.
  std::stringstream fields(first);
  std::vector<double> v;
  for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
  ASSERT_EQ(v.size(), 15u);
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  EXPECT_DOUBLE_EQ(v[4], 100.0);
  EXPECT_NEAR(v[9], 10.0, 1e-6);
  EXPECT_NEAR(v[10], -20.0, 1e-6);
  EXPECT_NEAR(v[11], 0.5, 1e-6);
}

TEST(OfflineEpisode, FliesEveryBaselineAndAPolicyFile)
{
  for (const std::string c : {"plos", "nlgl", "bs", "npfg"}) {
    const CliRun r = run({"episode", "--path", kTrainingPath, "--controller", c, "--e0", "0,30,1", "--s0", "500", "--duration", "1", "--out", temp(c + ".csv")});
    EXPECT_EQ(r.code, 0) << c << ": " << r.err;
  }
  const CliRun r = run({"episode", "--path", kTrainingPath, "--controller", "irl", "--policy", kSource + "/deploy/policies/default.yaml", "--duration", "1",
                     "--out", temp("p.csv")});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(OfflineCli, BadArgumentsAndFilesExitWithCode2AndAClearMessage)
{
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string csv = temp("bad.csv");
  const std::vector<Case> cases = {
      {{}, "usage"},
      {{"hover"}, "unknown command"},
      {{"episode", "--path", kTrainingPath, "--controller", "irl", "--out", csv}, "exactly one of --policy"},
      {{"episode", "--path", kTrainingPath, "--controller", "pid", "--out", csv}, "--controller"},
      {{"episode", "--path", kTrainingPath, "--controller", "irl", "--weights", "1,2,3", "--out", csv},
       "needs 9 weights"},
      {{"episode", "--path", kTrainingPath, "--controller", "bs", "--e0", "1,2", "--out", csv}, "--e0"},
      {{"episode", "--path", kTrainingPath, "--controller", "bs", "--dt", "fast", "--out", csv}, "--dt"},
      {{"episode", "--path", kTrainingPath, "--controller", "bs", "--out", csv, "--out", csv}, "twice"},
      {{"episode", "--path", kTrainingPath, "--controller", "bs", "--colour", "red", "--out", csv}, "unknown option"},
      {{"episode", "--path", "/nonexistent.yaml", "--controller", "bs", "--out", csv}, "/nonexistent.yaml"},
      // An infeasible v_d is blamed on where it came from: --vd here, not the path file's line.
      {{"episode", "--path", kTrainingPath, "--controller", "bs", "--vd", "30", "--out", csv},
       "--vd 30: path infeasible"},
      {{"evaluate", "--path", kHilPath, "--controller", "bs", "--vd", "25"}, "--vd 25: path infeasible"},
      {{"evaluate", "--path", kTrainingPath, "--policy", "/nonexistent/policy.yaml"}, "cannot open"},
      {{"evaluate", "--path", kTrainingPath, "--controller", "bs", "--starts", "0"}, "--starts"},
      {{"evaluate", "--path", kTrainingPath, "--controller", "bs", "--cost-q", "1,1"}, "--cost-q"},
      {{"evaluate", "--path", kTrainingPath, "--controller", "bs", "--cost-r", "1,0"}, "--cost-q/--cost-r"},
      {{"train", "--config", "/nonexistent/train.yaml"}, "cannot open"},
      {{"train"}, "--config"},
      {{"fly", "--path", kHilPath, "--controller", "pid"}, "--controller"},
      {{"fly", "--path", kHilPath, "--gusts", "strong"}, "--gusts"},
      {{"fly", "--path", kHilPath, "--controller", "plos", "--policy", kSource + "/deploy/policies/default.yaml"},
       "--policy only goes"},
      {{"fly", "--path", kHilPath, "--wind", "3"}, "--wind"},
      {{"fly", "--path", kHilPath, "--box", "18,10,0.6"}, "--box"},
      {{"fly", "--path", kHilPath, "--sim-set", "kinematic.airspeed_lag:=-1"}, "kinematic.airspeed_lag"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << (c.args.empty() ? "" : c.args[0]) << " " << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "message: " << r.err;
  }
}

TEST(OfflineEvaluate, ReportsFractionMeanAndWorstCost)
{
  const CliRun r = run({"evaluate", "--path", kTrainingPath, "--controller", "bs", "--starts", "5", "--seed", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("converged: 1 (5/5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean J:"), std::string::npos);
  EXPECT_NE(r.out.find("worst J:"), std::string::npos);
}

// --cost-q/--cost-r change the yardstick J is measured with, not the flight: the same starts converge
// the same way, and a heavier state weight makes J larger.
TEST(OfflineEvaluate, AnotherYardstickCostChangesJButNotTheFlight)
{
  const std::vector<std::string> base{"evaluate", "--path", kTrainingPath, "--controller", "bs", "--starts", "5",
                                      "--seed",   "3"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  };
  const CliRun table1 = with({});
  const CliRun heavier = with({"--cost-q", "10,10,10", "--cost-r", "1,1"});
  ASSERT_EQ(table1.code, 0) << table1.err;
  ASSERT_EQ(heavier.code, 0) << heavier.err;
  EXPECT_NE(table1.out.find("cost of J: Table 1"), std::string::npos) << table1.out;
  EXPECT_NE(heavier.out.find("cost of J: --cost-q/--cost-r (Q diag 10, 10, 10, R diag 1, 1)"), std::string::npos)
      << heavier.out;
  auto line = [](const std::string& out, const std::string& key) {
    const auto at = out.find(key);
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_EQ(line(table1.out, "converged:"), line(heavier.out, "converged:"));
  EXPECT_EQ(line(table1.out, "mean time to converge:"), line(heavier.out, "mean time to converge:"));
  auto mean_j = [&](const std::string& out) { return std::stod(line(out, "mean J:").substr(8)); };
  EXPECT_GT(mean_j(heavier.out), mean_j(table1.out));
}

TEST(OfflineEvaluate, SaysWhichVdAndBoxItFliesAndWhereTheyCameFrom)
{
  const std::string hil = kSource + "/deploy/paths/hil.yaml";
  const CliRun from_policy =
      run({"evaluate", "--path", hil, "--policy", kSource + "/deploy/policies/default.yaml", "--starts", "2"});
  ASSERT_EQ(from_policy.code, 0) << from_policy.err;
  EXPECT_NE(
      from_policy.out.find(
          "v_d: 19 m/s (from the policy file)  box: 14 <= u_v <= 24 m/s, |u_w| <= 0.6 rad/s (from the policy file)"),
      std::string::npos)
      << from_policy.out;
  const CliRun given =
      run({"evaluate", "--path", hil, "--controller", "bs", "--vd", "15", "--box", "10,18,0.6", "--starts", "2"});
  ASSERT_EQ(given.code, 0) << given.err;
  EXPECT_NE(given.out.find("v_d: 15 m/s (from --vd)  box: 10 <= u_v <= 18 m/s, |u_w| <= 0.6 rad/s (from --box)"),
            std::string::npos)
      << given.out;
  const CliRun file = run({"evaluate", "--path", hil, "--controller", "plos", "--starts", "2"});
  ASSERT_EQ(file.code, 0) << file.err;
  EXPECT_NE(
      file.out.find(
          "v_d: 15 m/s (from the path file)  box: 14 <= u_v <= 24 m/s, |u_w| <= 0.6 rad/s (from the default, Table 1)"),
      std::string::npos)
      << file.out;
}

TEST(OfflineCli, EveryCommandHasHelp)
{
  for (const std::string command : {"episode", "train", "evaluate"}) {
    for (const std::string flag : {"--help", "-h"}) {
      const CliRun r = run({command, flag});
      EXPECT_EQ(r.code, 0) << command << " " << flag << ": " << r.err;
      EXPECT_EQ(r.out.rfind("usage: curvetrack-offline " + command, 0), 0u) << r.out;
    }
    const CliRun also = run({"help", command});
    EXPECT_EQ(also.code, 0) << also.err;
  }
  // --help wins over the other options, even bad ones.
  EXPECT_EQ(run({"evaluate", "--path", "/nonexistent.yaml", "--help"}).code, 0);
  // train lists the configuration keys.
  const std::string train = run({"train", "--help"}).out;
  for (const char* key :
       {"path", "basis_params", "batch_size", "fixed_starts", "probe_starts", "relative_tolerance", "Q, R"})
    EXPECT_NE(train.find(key), std::string::npos) << key;
}

TEST(OfflineTrain, WritesAPolicyTheLoaderAccepts)
{
  const std::string cfg = temp("train.yaml"), policy = temp("policy.yaml");
  {
    std::ofstream out(cfg);
    out << "path: " << kTrainingPath << "\nbasis: trig9\nbasis_params: [50.0]\nbatch_size: 100\nmax_iterations: 2\nprobe_starts: 3\n";
  }
  const CliRun r = run({"train", "--config", cfg, "--out", policy});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("k=1 W=["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cond="), std::string::npos);
  // Counts, not fractions ("1 of 3 starts converge" said all three converged).
  EXPECT_NE(r.out.find("admissibility probe of W(0): 3 of 3 starts converge, 3 of 3 stay within 300 m"),
            std::string::npos)
      << r.out;
  const learning::PolicyFile p = learning::load_policy_file(policy);
  EXPECT_EQ(p.policy.basis->name(), "trig9");
  EXPECT_EQ(p.policy.weights.size(), 9);
}

// A v_d the training config sets, and the box cannot fly, is blamed on the config's v_d line.
TEST(OfflineTrain, AnInfeasibleVdOfTheConfigIsBlamedOnItsLine)
{
  const std::string cfg = temp("train_vd.yaml");
  {
    std::ofstream out(cfg);
    out << "path: " << kTrainingPath << "\nbasis: trig9\nbasis_params: [50.0]\nv_d: 25.0\nbatch_size: 100\n";
  }
  const CliRun r = run({"train", "--config", cfg, "--out", temp("never.yaml")});
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.err.find(cfg + ":4: v_d: path infeasible"), std::string::npos) << r.err;
}

// The value of one "name value" line of fly's output.
double metric(const std::string& out, const std::string& name)
{
  std::istringstream in(out);
  for (std::string key; in >> key;) {
    std::string value;
    in >> value;
    if (key == name) return std::stod(value);
  }
  ADD_FAILURE() << name << " not in " << out;
  return NAN;
}

TEST(OfflineFly, NpfgFliesTheSixDofLoopInWindInsideTheBoxAndReproducibly)
{
  const std::string csv = temp("fly.csv");
  const std::vector<std::string> args = {"fly",
                                         "--path",
                                         kHilPath,
                                         "--controller",
                                         "npfg",
                                         "--wind",
                                         "3,0",
                                         "--gusts",
                                         "light",
                                         "--seed",
                                         "7",
                                         "--duration",
                                         "60",
                                         "--csv",
                                         csv,
                                         "--sim-params",
                                         kSource + "/deploy/params/sim_flight_training.yaml"};
  const CliRun r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(metric(r.out, "commands_outside_box"), 0.0);
  EXPECT_LT(metric(r.out, "y_e_rmse_20"), 3.0) << r.out;
  EXPECT_LT(metric(r.out, "path_distance_rmse_20"), 2.0) << r.out;
  EXPECT_GT(metric(r.out, "min_z"), 50.0) << r.out;
  // Same seed, same flight; another gust seed, another flight.
  EXPECT_EQ(run(args).out, r.out);
  std::vector<std::string> other = args;
  other[10] = "8";
  EXPECT_NE(run(other).out, r.out);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("y_e"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GE(rows, 2900);  // 60 s at 50 Hz
}

}  // namespace
}  // namespace curvetrack::offline
