// The sim's run summary (services/sim/run_summary.hpp): the YAML read by the tests and the
// experiment, and the per-vehicle lines the launcher repeats.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>

#include "sim/run_summary.hpp"

using namespace curvetrack::sim;

namespace {

SimParams two_vehicles()
{
  SimParams p;
  p.model = VehicleModel::kKinematic;
  p.vehicles = {"/uav1", "/uav2"};
  p.dt = 0.02;
  p.seed = 5;
  return p;
}

void fly(Simulator& sim, int steps)
{
  for (int k = 0; k < steps; ++k) {
    sim.begin_step();
    sim.set_command(0, 19.0, 0.05);
    sim.set_command(1, 30.0, 0.0);  // outside the default box: clipped, counted
    sim.end_step();
  }
}

RunFigures figures()
{
  RunFigures f;
  f.wall_seconds = 0.5;
  f.rejected_paths = 1;
  f.clock_published = 50;
  f.vehicles.resize(2);
  f.vehicles[0].lockstep_timeouts = 2;
  f.vehicles[0].ignored_commands = 3;
  f.vehicles[0].tracking_samples = 40;
  f.vehicles[0].y_e_rmse = 1.234;
  f.vehicles[0].published = {{"sim/truth", 50}, {"sim/episode", 1}, {"state", 50}};
  f.vehicles[1].published = {{"sim/truth", 50}, {"sim/episode", 1}};
  return f;
}

}  // namespace

TEST(RunSummary, IsYamlWithTheRunsCountersAndTheFinalTruthToTheLastDigit)
{
  const SimParams p = two_vehicles();
  Simulator sim(p);
  fly(sim, 50);
  const YAML::Node y = YAML::Load(run_summary(p, sim, figures()));
  EXPECT_EQ(y["steps"].as<int>(), 50);
  EXPECT_DOUBLE_EQ(y["sim_time"].as<double>(), 1.0);
  EXPECT_DOUBLE_EQ(y["steps_per_second"].as<double>(), 100.0);
  EXPECT_EQ(y["rejected_paths"].as<int>(), 1);
  EXPECT_EQ(y["clock_published"].as<int>(), 50);
  const YAML::Node a = y["vehicles"]["/uav1"];
  EXPECT_EQ(a["lockstep_timeouts"].as<int>(), 2);
  EXPECT_EQ(a["ignored_commands"].as<int>(), 3);
  EXPECT_EQ(a["published"]["state"].as<int>(), 50);
  EXPECT_EQ(a["tracking"]["samples"].as<int>(), 40);
  EXPECT_DOUBLE_EQ(a["tracking"]["y_e_rmse"].as<double>(), 1.234);
  EXPECT_EQ(a["tracking"]["y_e_rmse_after_20s"].as<std::string>(), "nan");  // printed as C++ prints it
  EXPECT_EQ(a["final"]["x"].as<double>(), sim.truth(0).x);                  // bit for bit
  EXPECT_EQ(a["final"]["psi"].as<double>(), sim.truth(0).psi);
  const YAML::Node b = y["vehicles"]["/uav2"];
  EXPECT_FALSE(b["published"]["state"]);
  EXPECT_EQ(b["clipped_commands"].as<int>(), 50);
  EXPECT_EQ(b["crashed"].as<bool>(), false);
  EXPECT_TRUE(y["rejections"].IsMap());
}

TEST(RunSummary, OneLinePerVehicleSaysWhatIsUnknown)
{
  Simulator sim(two_vehicles());
  fly(sim, 50);
  const std::string lines = summary_lines(sim, figures());
  EXPECT_NE(lines.find("curvetrack-sim: summary: /uav1: 50 steps (1.0 s), y_e RMSE 1.23 m (n/a after 20 s), min z "),
            std::string::npos)
      << lines;
  EXPECT_NE(lines.find("curvetrack-sim: summary: /uav2: 50 steps (1.0 s), y_e RMSE n/a (no control/tracking received)"),
            std::string::npos)
      << lines;
  EXPECT_NE(lines.find("50 commands outside the box, not crashed\n"), std::string::npos) << lines;
}

TEST(RunSummary, TheRealtimeLoopsTimingIsReportedOnlyWhenGiven)
{
  const SimParams p = two_vehicles();
  Simulator sim(p);
  fly(sim, 10);
  RunFigures f = figures();
  EXPECT_FALSE(YAML::Load(run_summary(p, sim, f))["realtime_loop"]);
  EXPECT_FALSE(YAML::Load(run_summary(p, sim, f))["vehicles"]["/uav1"]["missed_periods"]);
  RealtimeLoopFigures r;
  r.samples = 8;
  r.p50_ms = 1.5;
  r.p99_ms = 4.0;
  r.max_ms = 4.5;
  r.missed_periods = 3;
  f.realtime_loop = r;
  f.vehicles[1].missed_periods = 3;
  const YAML::Node y = YAML::Load(run_summary(p, sim, f));
  EXPECT_EQ(y["realtime_loop"]["latency_ms"]["samples"].as<int>(), 8);
  EXPECT_DOUBLE_EQ(y["realtime_loop"]["latency_ms"]["p99"].as<double>(), 4.0);
  EXPECT_EQ(y["realtime_loop"]["missed_periods"].as<int>(), 3);
  EXPECT_EQ(y["vehicles"]["/uav1"]["missed_periods"].as<int>(), 0);
  EXPECT_EQ(y["vehicles"]["/uav2"]["missed_periods"].as<int>(), 3);
}
