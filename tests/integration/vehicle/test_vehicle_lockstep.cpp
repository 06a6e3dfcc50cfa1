// The vehicle side over real processes and Fast DDS in lockstep: curvetrack-sim (+ curvetrack-
// estimator) + curvetrack-scripted-commander, which answers every state and records sim/truth and
// state. The estimate tracks truth; one seed gives one truth stream; bad sim commands are refused
// and counted while the sim keeps stepping; bad parameters exit 2 before any DDS entity.
#include <gtest/gtest.h>

#include <regex>
#include <signal.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

std::string read_file(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// CSV rows (after the header) as numbers, keyed by the first column (stamp_ns).
std::map<long long, std::vector<double>> read_csv(const std::string& path)
{
  std::map<long long, std::vector<double>> rows;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    if (!row.empty()) rows[static_cast<long long>(row[0])] = row;
  }
  return rows;
}

// "key: value" of the first line starting with `key:` (after indentation) in the summary.
long long summary_value(const std::string& summary, const std::string& key)
{
  std::stringstream ss(summary);
  std::string line;
  while (std::getline(ss, line)) {
    const auto k = line.find_first_not_of(' ');
    if (k != std::string::npos && line.compare(k, key.size() + 1, key + ":") == 0)
      return std::stoll(line.substr(k + key.size() + 1));
  }
  return -1;
}

struct RunResult {
  std::string dir;
  std::string truth_csv, state_csv, summary;
  std::optional<int> sim_rc;
  std::string describe;
};

RunResult run_lockstep(const std::vector<std::string>& sim_params, bool with_estimator,
                       const std::vector<std::string>& commander_args = {})
{
  RunResult r;
  r.dir = curvetrack::test::make_temp_dir("curvetrack-vehicle");
  r.truth_csv = r.dir + "/truth.csv";
  r.state_csv = r.dir + "/state.csv";
  const std::string summary_file = r.dir + "/summary.yaml";
  std::unique_ptr<ChildProcess> estimator;
  if (with_estimator)
    estimator = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("curvetrack-estimator"), "--ns", "/uav1", "-p", "use_sim_time:=true", "-p", "publish_mode:=clock"});
  std::vector<std::string> cmd_argv{bin("curvetrack-scripted-commander"), "--ns", "/uav1", "--truth-csv", r.truth_csv,
                                    "--state-csv", r.state_csv};
  cmd_argv.insert(cmd_argv.end(), commander_args.begin(), commander_args.end());
  ChildProcess commander(cmd_argv);
  std::vector<std::string> sim_argv{bin("curvetrack-sim"), "--ns", "/uav1", "-p", "mode:=lockstep", "-p",
                                    "wait_for_truth_reader:=true", "-p", "summary_file:=" + summary_file};
  for (const std::string& p : sim_params) {
    sim_argv.push_back("-p");
    sim_argv.push_back(p);
  }
  if (!with_estimator) sim_argv.insert(sim_argv.end(), {"-p", "publish_state:=true"});
  ChildProcess sim(sim_argv);
  r.sim_rc = sim.wait_for_exit(60s);
  commander.signal(SIGTERM);
  commander.wait_for_exit(10s);
  if (estimator) {
    estimator->signal(SIGTERM);
    estimator->wait_for_exit(10s);
  }
  r.summary = read_file(summary_file);
  r.describe = sim.describe() + commander.describe() + (estimator ? estimator->describe() : "");
  return r;
}

}  // namespace

TEST(VehicleLockstep, EstimateTracksTruthOnTheFixedWingInGusts)
{
  const int steps = 1500;  // 30 s at dt 0.02
  const RunResult r = run_lockstep({"model:=fixed_wing", "wind.gusts:=light", "seed:=3", "max_steps:=" + std::to_string(steps)},
                                   /*with_estimator=*/true);
  ASSERT_EQ(r.sim_rc, std::optional<int>(0)) << r.describe;
  EXPECT_EQ(summary_value(r.summary, "steps"), steps) << r.summary;
  // Only the very first step may time out (before the first state crossed discovery).
  EXPECT_LE(summary_value(r.summary, "lockstep_timeouts"), 1) << r.summary;
  const auto truth = read_csv(r.truth_csv);
  const auto state = read_csv(r.state_csv);
  EXPECT_GE(truth.size(), static_cast<std::size_t>(steps * 0.99)) << r.describe;
  double sum_sq = 0.0;
  int n = 0, ok = 0;
  for (const auto& [stamp, s] : state) {
    if (stamp < 3'000'000'000LL) continue;  // initialisation and the first fixes
    const auto t = truth.find(stamp);
    if (t == truth.end()) continue;
    sum_sq += std::pow(s[1] - t->second[3], 2) + std::pow(s[2] - t->second[4], 2);
    ++n;
    if (s[8] == 0) ++ok;
  }
  ASSERT_GT(n, steps / 2) << "too few state/truth pairs\n" << r.describe;
  const double rmse = std::sqrt(sum_sq / n);
  std::cout << "position RMSE " << rmse << " m over " << n << " states\n";
  // GNSS white noise is 0.5 m per axis at 5 Hz; the filter does better (0.2-0.3 m measured).
  EXPECT_LT(rmse, 1.0) << "position RMSE " << rmse << " m over " << n << " states";
  EXPECT_GE(ok, n * 95 / 100) << "states with status OK";
}

TEST(VehicleLockstep, SameSeedGivesIdenticalTruthStreamAndAnotherSeedDoesNot)
{
  const std::vector<std::string> base{"model:=fixed_wing", "wind.gusts:=moderate", "max_steps:=400"};
  auto with_seed = [&](const std::string& seed) {
    std::vector<std::string> p = base;
    p.push_back("seed:=" + seed);
    return run_lockstep(p, /*with_estimator=*/false);
  };
  const RunResult a = with_seed("7");
  const RunResult b = with_seed("7");
  const RunResult c = with_seed("8");
  ASSERT_EQ(a.sim_rc, std::optional<int>(0)) << a.describe;
  ASSERT_EQ(b.sim_rc, std::optional<int>(0)) << b.describe;
  ASSERT_EQ(c.sim_rc, std::optional<int>(0)) << c.describe;
  const std::string ta = read_file(a.truth_csv), tb = read_file(b.truth_csv), tc = read_file(c.truth_csv);
  EXPECT_EQ(std::count(ta.begin(), ta.end(), '\n'), 401) << "header + one row per step";
  EXPECT_EQ(ta, tb) << "same seed, different truth streams";
  EXPECT_NE(ta, tc) << "the seed must matter (gusts)";
}

// With the estimator in the loop too: a step's sensors and its /clock travel the same transport
// and thread, so every state is fused from exactly the measurements up to its step.
TEST(VehicleLockstep, WithTheEstimatorSameSeedGivesIdenticalStatesAndFinalTruth)
{
  const std::vector<std::string> params{"model:=fixed_wing", "wind.gusts:=light", "seed:=5", "max_steps:=400"};
  const RunResult a = run_lockstep(params, /*with_estimator=*/true);
  const RunResult b = run_lockstep(params, /*with_estimator=*/true);
  ASSERT_EQ(a.sim_rc, std::optional<int>(0)) << a.describe;
  ASSERT_EQ(b.sim_rc, std::optional<int>(0)) << b.describe;
  // No step waited for its timeout, not even the first (the lockstep hops are durable).
  EXPECT_EQ(summary_value(a.summary, "lockstep_timeouts"), 0) << a.summary;
  EXPECT_EQ(summary_value(b.summary, "lockstep_timeouts"), 0) << b.summary;
  const std::string sa = read_file(a.state_csv), sb = read_file(b.state_csv);
  EXPECT_EQ(std::count(sa.begin(), sa.end(), '\n'), 401) << "header + one state per step";
  EXPECT_EQ(sa, sb) << "same inputs, different estimates";
  auto final_line = [](const std::string& summary) {
    const auto k = summary.find("final: ");
    return k == std::string::npos ? std::string() : summary.substr(k, summary.find('\n', k) - k);
  };
  EXPECT_FALSE(final_line(a.summary).empty()) << a.summary;
  EXPECT_EQ(final_line(a.summary), final_line(b.summary));
}

TEST(VehicleLockstep, BadSimCommandsAreRejectedAndCountedWhileTheSimKeepsStepping)
{
  const RunResult r = run_lockstep({"model:=kinematic", "max_steps:=150", "map_radius:=5000"}, /*with_estimator=*/false,
                                   {"--bad-sim-commands", "--clip-at-step", "10"});
  ASSERT_EQ(r.sim_rc, std::optional<int>(0)) << r.describe;
  EXPECT_EQ(summary_value(r.summary, "steps"), 150) << r.summary;
  // The NaN pose is refused by the rules of every subscription (dds/sample_rules.hpp) before the
  // sim sees it; the other three by the sim's own checks.
  EXPECT_EQ(summary_value(r.summary, "rejected_sim_commands"), 3) << r.summary;
  for (const char* why : {"unknown vehicle", "reset off the map", "no path for a Frenet reset"})
    EXPECT_NE(r.summary.find(std::string("\"") + why + "\": 1"), std::string::npos) << why << "\n" << r.summary;
  EXPECT_NE(r.describe.find("/uav1/sim/command sample rejected: x: non-finite value nan"), std::string::npos)
      << r.describe;
  EXPECT_EQ(summary_value(r.summary, "clipped_commands"), 1) << r.summary;
  EXPECT_EQ(summary_value(r.summary, "resets"), 1) << r.summary;
  EXPECT_EQ(summary_value(r.summary, "episode"), 1) << r.summary;
  // The good reset took effect and the new episode ran on.
  const auto truth = read_csv(r.truth_csv);
  const std::vector<double>* first_of_episode1 = nullptr;
  int episode1_rows = 0;
  for (const auto& [stamp, row] : truth) {
    if (row[2] != 1) continue;
    if (!first_of_episode1) first_of_episode1 = &row;
    ++episode1_rows;
  }
  ASSERT_NE(first_of_episode1, nullptr) << r.describe;
  EXPECT_EQ((*first_of_episode1)[1], 0) << "step counter restarts at the reset";
  EXPECT_NEAR((*first_of_episode1)[3], 100.0, 1e-9);
  EXPECT_NEAR((*first_of_episode1)[4], 50.0, 1e-9);
  EXPECT_GT(episode1_rows, 80);
  EXPECT_EQ(truth.rbegin()->second[15], 1) << "clipped count in the truth stream";
  EXPECT_LE(summary_value(r.summary, "lockstep_timeouts"), 1) << r.summary;
}

TEST(VehicleLockstep, BadParametersExitWithCode2BeforeAnyDds)
{
  ChildProcess sim({bin("curvetrack-sim"), "-p", "model:=glider"});
  EXPECT_EQ(sim.wait_for_exit(10s), std::optional<int>(2)) << sim.describe();
  EXPECT_NE(sim.errors().find("model"), std::string::npos) << sim.describe();
  ChildProcess estimator({bin("curvetrack-estimator"), "-p", "publish_mode:=clock"});
  EXPECT_EQ(estimator.wait_for_exit(10s), std::optional<int>(2)) << estimator.describe();
  EXPECT_NE(estimator.errors().find("use_sim_time"), std::string::npos) << estimator.describe();
}

TEST(VehicleLockstep, TwoVehiclesInOneSimAreSteppedTogetherAndIndependently)
{
  const std::string dir = curvetrack::test::make_temp_dir("curvetrack-vehicle2");
  ChildProcess uav1({bin("curvetrack-scripted-commander"), "--ns", "/uav1", "--truth-csv", dir + "/uav1.csv"});
  ChildProcess uav2({bin("curvetrack-scripted-commander"), "--ns", "/uav2", "--truth-csv", dir + "/uav2.csv", "--constant"});
  ChildProcess sim({bin("curvetrack-sim"), "-p", "mode:=lockstep", "-p", "vehicles:=[/uav1, /uav2]", "-p",
                    "initial_poses:=[0, 0, 0, 19, 0, 500, 3.14, 19]", "-p", "publish_state:=true", "-p",
                    "wait_for_truth_reader:=true", "-p", "max_steps:=300", "-p", "summary_file:=" + dir + "/summary.yaml"});
  ASSERT_EQ(sim.wait_for_exit(60s), std::optional<int>(0)) << sim.describe() << uav1.describe() << uav2.describe();
  uav1.signal(SIGTERM);
  uav2.signal(SIGTERM);
  uav1.wait_for_exit(10s);
  uav2.wait_for_exit(10s);
  const std::string summary = read_file(dir + "/summary.yaml");
  EXPECT_NE(summary.find("\"/uav2\":"), std::string::npos) << summary;
  const auto a = read_csv(dir + "/uav1.csv");
  const auto b = read_csv(dir + "/uav2.csv");
  ASSERT_EQ(a.size(), 300u);
  ASSERT_EQ(b.size(), 300u);
  // uav2 flies the constant command straight west from y = 500; uav1 its scripted turns.
  EXPECT_NEAR(b.rbegin()->second[4], 500.0 + 19.0 * 6.0 * std::sin(3.14), 0.5);
  EXPECT_LT(b.rbegin()->second[3], -100.0);
  EXPECT_GT(a.rbegin()->second[3], 100.0);
  EXPECT_NE(a.rbegin()->second[14], 0.0) << "uav1 got its own (turning) commands";
  EXPECT_EQ(b.rbegin()->second[14], 0.0);
}

TEST(VehicleLockstep, SimWaitingForPeersStopsCleanlyOnSigtermAndPrintsItsSummary)
{
  ChildProcess sim({bin("curvetrack-sim"), "--ns", "/lonely", "-p", "mode:=lockstep", "-p", "startup_timeout:=30"});
  ASSERT_TRUE(sim.wait_for_output("waiting up to", 30s)) << sim.describe();
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait_for_exit(2s), std::optional<int>(0)) << sim.describe();
  EXPECT_NE(sim.output().find("lockstep_timeouts:"), std::string::npos) << sim.describe();
}

TEST(VehicleRealtime, ClippedAndRejectedCommandsShowInTheSimsDiagnostics)
{
  // Realtime for 6 s of wall time (slack for discovery on a loaded machine), so the 1 Hz diagnostics are published while the sim runs
  // (the realtime sim does not wait for peers; the commander counts its own steps).
  // Realtime: the sim flies the latest command at each step, so out-of-box commands go out for
  // 25 steps (0.5 s) — enough that some step uses one however the two processes interleave.
  ChildProcess commander({bin("curvetrack-scripted-commander"), "--ns", "/uav1", "--bad-sim-commands", "--clip-at-step",
                          "10", "--clip-steps", "25"});
  ChildProcess sim({bin("curvetrack-sim"), "--ns", "/uav1", "-p", "mode:=realtime", "-p", "publish_state:=true", "-p",
                    "duration:=6"});
  ASSERT_EQ(sim.wait_for_exit(30s), std::optional<int>(0)) << sim.describe();
  commander.signal(SIGTERM);
  ASSERT_EQ(commander.wait_for_exit(10s), std::optional<int>(0)) << commander.describe();
  const std::string out = commander.output();
  EXPECT_NE(out.find("sim diagnostics level 1"), std::string::npos) << "WARN after a clipped command\n" << out;
  EXPECT_TRUE(std::regex_search(out, std::regex(" clipped_commands=[1-9]"))) << out;
  // The NaN pose is refused by the subscription's rules, the other three by the sim.
  EXPECT_NE(out.find(" rejected_sim_commands=3"), std::string::npos) << out;
  EXPECT_NE(out.find(" rejected_samples:/uav1/sim/command=1"), std::string::npos) << out;
  EXPECT_NE(out.find(" resets=1"), std::string::npos) << out;
  EXPECT_TRUE(std::regex_search(sim.output(), std::regex("clipped_commands: [1-9]"))) << sim.output();
  // Realtime: the summary measures the loop (steps answered, their latency) and counts missed periods.
  EXPECT_TRUE(
      std::regex_search(sim.output(), std::regex(R"(realtime_loop:.*\n  latency_ms: \{samples: [1-9][0-9]*, p50: )")))
      << sim.output();
  EXPECT_TRUE(std::regex_search(sim.output(), std::regex(R"(\n  missed_periods: [0-9]+)"))) << sim.output();
}

TEST(VehicleLockstep, AVehicleThatHitsTheGroundStopsIsReportedAndTheOtherFliesOn)
{
  // Two published Aerosondes in one lockstep sim; /uav2 is commanded 3 m/s (its autopilot floor
  // lowered so the command is flown: it stalls and sinks), /uav1 cruises at 19 m/s.
  const std::string dir = curvetrack::test::make_temp_dir("curvetrack-crash");
  ChildProcess uav1(
      {bin("curvetrack-scripted-commander"), "--ns", "/uav1", "--truth-csv", dir + "/uav1.csv", "--constant"});
  ChildProcess uav2(
      {bin("curvetrack-scripted-commander"), "--ns", "/uav2", "--truth-csv", dir + "/uav2.csv", "--airspeed", "3"});
  // --ns /uav2: the sim's diagnostics go to /uav2/diagnostics, where that commander listens.
  ChildProcess sim({bin("curvetrack-sim"),
                    "--ns",
                    "/uav2",
                    "-p",
                    "mode:=lockstep",
                    "-p",
                    "model:=fixed_wing",
                    "-p",
                    "vehicles:=[/uav1, /uav2]",
                    "-p",
                    "initial_poses:=[0, 0, 0, 19, 0, 500, 0, 19]",
                    "-p",
                    "publish_state:=true",
                    "-p",
                    "publish_sensors:=false",
                    "-p",
                    "box.v_min:=2",
                    "-p",
                    "fixed_wing.airspeed_min:=2",
                    "-p",
                    "floor_altitude:=90",
                    "-p",
                    "wait_for_truth_reader:=true",
                    "-p",
                    "duration:=60",
                    "-p",
                    "summary_file:=" + dir + "/summary.yaml"});
  ASSERT_EQ(sim.wait_for_exit(120s), std::optional<int>(0)) << sim.describe() << uav1.describe() << uav2.describe();
  uav1.signal(SIGTERM);
  uav2.signal(SIGTERM);
  ASSERT_EQ(uav2.wait_for_exit(10s), std::optional<int>(0)) << uav2.describe();
  uav1.wait_for_exit(10s);
  // The crash: an ERROR line naming the vehicle; sim/truth says so on the vehicle's last sample.
  EXPECT_TRUE(std::regex_search(sim.errors(), std::regex("error: /uav2 crashed at t = [0-9.]+ s"))) << sim.errors();
  const auto b = read_csv(dir + "/uav2.csv");
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b.rbegin()->second.back(), 1.0) << "the last /uav2 sample is flagged crashed";
  EXPECT_LE(b.rbegin()->second[5], 90.0) << "z at the crash";
  std::size_t flagged = 0;
  for (const auto& [stamp, row] : b) flagged += row.back() == 1.0;
  EXPECT_EQ(flagged, 1u);
  // /uav1 flew the whole minute; /uav2 stopped being stepped at its crash.
  const std::string summary = read_file(dir + "/summary.yaml");
  const auto a = read_csv(dir + "/uav1.csv");
  EXPECT_GE(a.rbegin()->first, 59'000'000'000LL) << summary;
  EXPECT_LT(b.rbegin()->first, 59'000'000'000LL) << summary;
  const std::size_t uav2_at = summary.find("\"/uav2\":");
  ASSERT_NE(uav2_at, std::string::npos) << summary;
  EXPECT_NE(summary.find("crashed: false"), std::string::npos) << summary;
  EXPECT_NE(summary.find("crashed: true", uav2_at), std::string::npos) << summary;
  EXPECT_NE(summary.find("crashes: 1", uav2_at), std::string::npos) << summary;
  EXPECT_TRUE(std::regex_search(sim.output(), std::regex("summary: /uav2: .*CRASHED at t = "))) << sim.output();
  EXPECT_TRUE(std::regex_search(sim.output(), std::regex("summary: /uav1: .*not crashed"))) << sim.output();
  // The sim's last diagnostics: ERROR, with the crash counted.
  const std::string diag = uav2.output();
  EXPECT_NE(diag.find("sim diagnostics level 2"), std::string::npos) << diag;
  EXPECT_NE(diag.find(" crashes=1"), std::string::npos) << diag;
}
