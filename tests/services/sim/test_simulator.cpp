// The sim's logic without DDS: determinism, the actuator box, sim commands (validated, applied at
// the next boundary, announced), Frenet resets, pause/resume, wind, sensors, several vehicles.
#include <gtest/gtest.h>

#include <cmath>

#include "config/params_file.hpp"
#include "sim/sim.hpp"

using namespace curvetrack::sim;

namespace {

SimParams params(VehicleModel model = VehicleModel::kKinematic, std::vector<std::string> vehicles = {"/uav1"})
{
  SimParams p;
  p.model = model;
  p.vehicles = std::move(vehicles);
  p.dt = 0.02;
  return p;
}

// Runs n steps with a scripted command on every vehicle; returns the truth x of vehicle 0 per step.
std::vector<curvetrack::aircraft::TruthState> run(Simulator& sim, int n, std::size_t vehicle = 0)
{
  std::vector<curvetrack::aircraft::TruthState> out;
  for (int k = 0; k < n; ++k) {
    const auto o = sim.begin_step();
    out.push_back(o[vehicle].truth);
    const double t = static_cast<double>(sim.time_ns()) * 1e-9;
    for (std::size_t i = 0; i < sim.vehicle_count(); ++i) sim.set_command(i, 19.0 + std::sin(0.3 * t), 0.1 * std::sin(0.2 * t));
    sim.end_step();
  }
  return out;
}

curvetrack::path::Path square_path()
{
  return curvetrack::path::Path({{0, 0}, {400, 0}, {400, 400}, {0, 400}}, true);
}

}  // namespace

TEST(Simulator, FixedWingInGustsIsAPureFunctionOfTheSeed)
{
  SimParams p = params(VehicleModel::kFixedWing);
  p.gusts = GustLevel::kModerate;
  p.seed = 11;
  Simulator a(p), b(p);
  p.seed = 12;
  Simulator c(p);
  const auto ta = run(a, 200), tb = run(b, 200), tc = run(c, 200);
  bool any_difference = false;
  for (std::size_t k = 0; k < ta.size(); ++k) {
    ASSERT_EQ(ta[k].x, tb[k].x) << k;
    ASSERT_EQ(ta[k].y, tb[k].y) << k;
    ASSERT_EQ(ta[k].wind_x, tb[k].wind_x) << k;
    any_difference = any_difference || ta[k].x != tc[k].x;
  }
  EXPECT_TRUE(any_difference);
  EXPECT_NEAR(ta.back().time, 199 * 0.02, 1e-9);
}

TEST(Simulator, SensorStreamsAreSeededAndReleasedAfterTheirLatency)
{
  SimParams p = params();
  Simulator a(p), b(p);
  int gnss = 0, imu = 0, airspeed = 0;
  for (int k = 0; k < 100; ++k) {  // 2 s
    const auto oa = a.begin_step();
    const auto ob = b.begin_step();
    const double t = static_cast<double>(a.time_ns()) * 1e-9;
    ASSERT_EQ(oa[0].gnss.size(), ob[0].gnss.size());
    for (std::size_t i = 0; i < oa[0].gnss.size(); ++i) {
      EXPECT_EQ(oa[0].gnss[i].x, ob[0].gnss[i].x);
      EXPECT_LE(oa[0].gnss[i].stamp + p.gnss.latency, t + 1e-9);
      EXPECT_GE(oa[0].gnss[i].stamp + p.gnss.latency, t - p.dt - 1e-9) << "released at the first step after its latency";
    }
    gnss += static_cast<int>(oa[0].gnss.size());
    imu += static_cast<int>(oa[0].imu.size());
    airspeed += static_cast<int>(oa[0].airspeed.size());
    a.end_step();
    b.end_step();
  }
  // 5 Hz GNSS over 2 s minus its 0.1 s latency; IMU capped at one per 0.02 s step; airspeed 20 Hz.
  EXPECT_NEAR(gnss, 10, 1);
  EXPECT_NEAR(imu, 100, 1);
  EXPECT_NEAR(airspeed, 40, 1);
}

TEST(Simulator, CommandsOutsideTheBoxAreClippedCountedAndNonFiniteOnesHeld)
{
  Simulator sim(params());
  sim.begin_step();
  sim.set_command(0, 30.0, 0.0);
  sim.end_step();
  auto t = sim.begin_step()[0].truth;
  EXPECT_DOUBLE_EQ(t.u_v, 24.0);
  EXPECT_EQ(t.clipped_commands, 1u);
  EXPECT_EQ(sim.counters(0).clipped_commands, 1u);
  sim.set_command(0, NAN, 0.1);
  sim.end_step();
  t = sim.begin_step()[0].truth;
  EXPECT_DOUBLE_EQ(t.u_v, 24.0) << "the last valid command is held";
  EXPECT_EQ(sim.counters(0).non_finite_commands, 1u);
  EXPECT_EQ(sim.counters(0).clipped_commands, 1u);
}

TEST(Simulator, BadSimCommandsAreRejectedWithAReasonAndCounted)
{
  SimParams p = params();
  p.map_radius = 1000.0;
  Simulator sim(p);
  SimCommandData c;
  c.kind = static_cast<uint8_t>(CommandKind::kResetPose);
  c.x = NAN;
  EXPECT_EQ(sim.submit(c, 0), "non-finite field");
  c.x = 5000.0;
  EXPECT_EQ(sim.submit(c, 0), "reset off the map");
  c.x = 0.0;
  c.vehicle = "/uav9";
  EXPECT_EQ(sim.submit(c, 0), "unknown vehicle");
  c.vehicle = "";
  c.kind = static_cast<uint8_t>(CommandKind::kResetFrenet);
  EXPECT_EQ(sim.submit(c, 0), "no path for a Frenet reset");
  c.kind = 17;
  EXPECT_EQ(sim.submit(c, 0), "unknown kind 17");
  c.kind = static_cast<uint8_t>(CommandKind::kSetWind);
  c.wind_x = 100.0;
  EXPECT_EQ(sim.submit(c, 0), "wind above max_wind");
  c.wind_x = 1.0;
  c.gusts = 3;
  EXPECT_EQ(sim.submit(c, 0), "unknown gust level");
  c.kind = static_cast<uint8_t>(CommandKind::kResetPose);
  c.airspeed = -1.0;
  EXPECT_EQ(sim.submit(c, 0), "airspeed out of range");
  EXPECT_EQ(sim.counters(0).rejected_sim_commands, 8u);
  EXPECT_EQ(sim.rejections().at("non-finite field"), 1u);
  // Nothing changed: the vehicle flies on from its start pose.
  const auto o = sim.begin_step();
  EXPECT_EQ(o[0].truth.x, 0.0);
  EXPECT_EQ(o[0].episode, 0u);
}

TEST(Simulator, PoseResetAppliesAtTheNextBoundaryAndIsAnnounced)
{
  Simulator sim(params());
  auto first = sim.begin_step();
  ASSERT_TRUE(first[0].episode_start) << "episode 0 is announced at t = 0";
  EXPECT_EQ(first[0].episode_start->episode, 0u);
  sim.end_step();
  run(sim, 10);
  SimCommandData c;
  c.kind = static_cast<uint8_t>(CommandKind::kResetPose);
  c.episode = 4;
  c.x = 100.0;
  c.y = -20.0;
  c.psi = 1.0;
  c.airspeed = 21.0;
  ASSERT_EQ(sim.submit(c, 0), "");
  const std::int64_t t_r = sim.time_ns();
  const auto o = sim.begin_step();
  ASSERT_TRUE(o[0].episode_start);
  EXPECT_EQ(o[0].episode_start->stamp_ns, t_r);
  EXPECT_EQ(o[0].episode_start->episode, 4u);
  EXPECT_EQ(o[0].episode_start->vehicle, "/uav1");
  EXPECT_EQ(o[0].episode, 4u);
  EXPECT_EQ(o[0].step, 0u);
  EXPECT_DOUBLE_EQ(o[0].truth.x, 100.0);
  EXPECT_DOUBLE_EQ(o[0].truth.y, -20.0);
  EXPECT_DOUBLE_EQ(o[0].truth.psi, 1.0);
  EXPECT_DOUBLE_EQ(o[0].truth.airspeed, 21.0);
  EXPECT_EQ(sim.counters(0).resets, 1u);
  EXPECT_FALSE(sim.begin_step()[0].episode_start) << "announced once";
}

TEST(Simulator, FrenetResetPlacesTheVehicleAtTheRequestedError)
{
  Simulator sim(params());
  const auto path = square_path();
  sim.set_path(0, 3, 18.0, path);
  SimCommandData c;
  c.kind = static_cast<uint8_t>(CommandKind::kResetFrenet);
  c.episode = 2;
  c.path_id = 7;
  c.s0 = 250.0;
  c.x_e = 5.0;
  c.y_e = -12.0;
  c.psi_e = 0.4;
  EXPECT_EQ(sim.submit(c, 0), "unknown path_id");
  c.path_id = 3;
  ASSERT_EQ(sim.submit(c, 0), "");
  const auto o = sim.begin_step();
  ASSERT_TRUE(o[0].episode_start);
  EXPECT_EQ(o[0].episode_start->path_id, 3u);
  EXPECT_DOUBLE_EQ(o[0].episode_start->s0, 250.0);
  const auto vtp = path.at(250.0);
  const auto& t = o[0].truth;
  const double x_e = std::cos(vtp.psi) * (t.x - vtp.x) + std::sin(vtp.psi) * (t.y - vtp.y);
  const double y_e = -std::sin(vtp.psi) * (t.x - vtp.x) + std::cos(vtp.psi) * (t.y - vtp.y);
  EXPECT_NEAR(x_e, 5.0, 1e-9);
  EXPECT_NEAR(y_e, -12.0, 1e-9);
  EXPECT_NEAR(std::remainder(t.psi - vtp.psi, 2 * M_PI), 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(t.airspeed, 18.0) << "a Frenet reset without airspeed starts at the path's v_d";
}

TEST(Simulator, PausedVehicleIsFrozenAndResumesWhereItStopped)
{
  Simulator sim(params());
  run(sim, 5);
  SimCommandData pause;
  pause.kind = static_cast<uint8_t>(CommandKind::kPause);
  ASSERT_EQ(sim.submit(pause, 0), "");
  auto o = sim.begin_step();
  EXPECT_FALSE(o[0].running);
  const double x = sim.truth(0).x;
  for (int k = 0; k < 10; ++k) {
    sim.end_step();
    EXPECT_FALSE(sim.begin_step()[0].running);
  }
  EXPECT_EQ(sim.truth(0).x, x);
  SimCommandData resume;
  resume.kind = static_cast<uint8_t>(CommandKind::kResume);
  ASSERT_EQ(sim.submit(resume, 0), "");
  sim.end_step();
  o = sim.begin_step();
  EXPECT_TRUE(o[0].running);
  sim.end_step();
  EXPECT_GT(sim.truth(0).x, x);
}

TEST(Simulator, SetWindChangesTheSteadyWindAtTheNextBoundary)
{
  Simulator sim(params());
  run(sim, 3);
  SimCommandData c;
  c.kind = static_cast<uint8_t>(CommandKind::kSetWind);
  c.wind_x = 3.0;
  c.wind_y = -4.0;
  ASSERT_EQ(sim.submit(c, 0), "");
  const auto o = sim.begin_step();
  EXPECT_DOUBLE_EQ(o[0].truth.wind_x, 3.0);
  EXPECT_DOUBLE_EQ(o[0].truth.wind_y, -4.0);
}

TEST(Simulator, VehiclesAreIndependent)
{
  Simulator one(params(VehicleModel::kFixedWing, {"/uav1"}));
  Simulator two(params(VehicleModel::kFixedWing, {"/uav1", "/uav2"}));
  ASSERT_EQ(two.find_vehicle("/uav2"), std::optional<std::size_t>(1));
  SimCommandData c;
  c.kind = static_cast<uint8_t>(CommandKind::kResetPose);
  c.x = 500.0;
  c.episode = 1;
  ASSERT_EQ(two.submit(c, 1), "");
  for (int k = 0; k < 100; ++k) {
    const auto a = one.begin_step();
    const auto b = two.begin_step();
    ASSERT_EQ(a[0].truth.x, b[0].truth.x) << k;
    ASSERT_EQ(a[0].imu.size(), b[0].imu.size());
    if (!a[0].imu.empty()) {
      ASSERT_EQ(a[0].imu[0].heading, b[0].imu[0].heading);
    }
    one.set_command(0, 20.0, 0.1);
    two.set_command(0, 20.0, 0.1);
    two.set_command(1, 15.0, -0.3);
    one.end_step();
    two.end_step();
  }
  EXPECT_EQ(two.episode(0), 0u);
  EXPECT_EQ(two.episode(1), 1u);
  EXPECT_GT(two.truth(1).x, 400.0);
}

TEST(Simulator, LightAirframeVariantHoldsTheHilSpeedRangeThePublishedOneCannot)
{
  // The HIL box (10 <= u_v <= 18, v_d = 15) is below the published Aerosonde's 14.5 m/s minimum
  // level-flight speed; the 7 kg variant (inertia scaled) trims down to 10.5 m/s.
  auto fly_at = [](double mass, double airspeed_min, double command) {
    SimParams p = params(VehicleModel::kFixedWing);
    p.box = curvetrack::InputBox{10.0, 18.0, 0.6};
    p.mass = mass;
    p.airspeed_min = airspeed_min;
    p.design_airspeed = 15.0;
    p.initial_poses = {InitialPose{{0.0, 0.0, 0.0}, 15.0}};
    Simulator sim(p);
    curvetrack::aircraft::TruthState last;
    for (int k = 0; k < 1500; ++k) {  // 30 s
      last = sim.begin_step()[0].truth;
      sim.set_command(0, command, 0.0);
      sim.end_step();
    }
    return last;
  };
  const auto light = fly_at(7.0, 11.0, 12.0);
  EXPECT_NEAR(light.airspeed, 12.0, 0.5);
  EXPECT_NEAR(light.z, 100.0, 5.0);
  // The published airframe refuses the same command: its autopilot floor keeps it at 16 m/s.
  const auto published = fly_at(0.0, 16.0, 12.0);
  EXPECT_GT(published.airspeed, 15.0);
}

TEST(Simulator, AVehicleThatReachesTheFloorCrashesStopsAndIsReportedOnceWhileTheOthersGoOn)
{
  // Two published Aerosondes; /uav2 is commanded far below stall (its autopilot floor lowered so
  // the command is flown): it sinks; /uav1 cruises.
  SimParams p = params(VehicleModel::kFixedWing, {"/uav1", "/uav2"});
  p.box = curvetrack::InputBox{2.0, 24.0, 0.6};
  p.airspeed_min = 2.0;
  p.floor_altitude = 90.0;
  p.stop_when_all_crashed = false;
  Simulator sim(p);
  int crash_reports = 0;
  double crash_report_z = 0.0;
  for (int k = 0; k < 3000 && !sim.ground(1).crashed; ++k) {
    sim.begin_step();
    sim.set_command(0, 19.0, 0.0);
    sim.set_command(1, 3.0, 0.0);
    sim.end_step();
  }
  ASSERT_TRUE(sim.ground(1).crashed) << "min z " << sim.ground(1).min_z;
  const double crash_time = sim.ground(1).crash_time;
  EXPECT_GT(crash_time, 0.0);
  EXPECT_LE(sim.ground(1).crash_z, 90.0);
  EXPECT_EQ(sim.counters(1).crashes, 1u);
  EXPECT_FALSE(sim.running(1));
  EXPECT_FALSE(sim.all_crashed());
  const std::uint64_t steps_at_crash = sim.counters(1).steps;
  for (int k = 0; k < 100; ++k) {
    const auto o = sim.begin_step();
    EXPECT_TRUE(o[0].running);
    EXPECT_FALSE(o[1].running);  // not stepped, no command awaited
    if (o[1].crashed_now) {
      ++crash_reports;
      crash_report_z = o[1].truth.z;
    }
    sim.set_command(0, 19.0, 0.0);
    sim.end_step();
  }
  EXPECT_EQ(crash_reports, 1) << "the crash state goes out once";
  EXPECT_LE(crash_report_z, 90.0);
  EXPECT_EQ(sim.counters(1).steps, steps_at_crash);
  EXPECT_GT(sim.counters(0).steps, steps_at_crash);
  EXPECT_FALSE(sim.ground(0).crashed);
  EXPECT_GT(sim.ground(0).min_z, 95.0);
  EXPECT_LE(sim.ground(1).min_z, 90.0);
  // A reset flies it again; the crash stays counted.
  SimCommandData reset;
  reset.kind = static_cast<std::uint8_t>(CommandKind::kResetPose);
  reset.episode = 1;
  reset.x = 0.0;
  reset.y = 0.0;
  reset.airspeed = 19.0;
  ASSERT_EQ(sim.submit(reset, 1), "");
  const auto o = sim.begin_step();
  EXPECT_TRUE(o[1].running);
  EXPECT_FALSE(sim.ground(1).crashed);
  EXPECT_EQ(sim.counters(1).crashes, 1u);
  EXPECT_NEAR(o[1].truth.z, 100.0, 1e-9);
}

TEST(Simulator, AllCrashedIsKnownSoTheRunCanEnd)
{
  SimParams p = params(VehicleModel::kFixedWing);
  p.box = curvetrack::InputBox{2.0, 24.0, 0.6};
  p.airspeed_min = 2.0;
  p.floor_altitude = 95.0;
  Simulator sim(p);
  int k = 0;
  for (; k < 3000 && !sim.ground(0).crashed; ++k) {
    sim.begin_step();
    sim.set_command(0, 3.0, 0.0);
    sim.end_step();
  }
  ASSERT_TRUE(sim.ground(0).crashed);
  // Not yet: the crash has not been published (the run must not end before sim/truth says so).
  EXPECT_FALSE(sim.all_crashed());
  const auto o = sim.begin_step();
  EXPECT_TRUE(o[0].crashed_now);
  EXPECT_FALSE(o[0].running);
  EXPECT_TRUE(sim.all_crashed());
}

TEST(Simulator, CommandsOutsideWhatTheAirframeHoldsAreCountedNotClipped)
{
  // The published airframe (airspeed_min 16 m/s) in the HIL box: a 12 m/s command is inside the
  // box (not clipped) but below what the airframe holds.
  SimParams p = params(VehicleModel::kFixedWing);
  p.box = curvetrack::InputBox{10.0, 18.0, 0.6};
  p.initial_poses = {InitialPose{{0.0, 0.0, 0.0}, 16.0}};
  Simulator sim(p);
  for (int k = 0; k < 10; ++k) {
    sim.begin_step();
    sim.set_command(0, k < 4 ? 12.0 : 17.0, 0.0);
    sim.end_step();
  }
  EXPECT_EQ(sim.counters(0).unflyable_commands, 4u);
  EXPECT_EQ(sim.counters(0).clipped_commands, 0u);
  EXPECT_NE(sim.first_unflyable().find("12 m/s"), std::string::npos) << sim.first_unflyable();
  EXPECT_NE(sim.first_unflyable().find("airspeed_min 16"), std::string::npos) << sim.first_unflyable();
  // The kinematic model flies every airspeed of its box.
  SimParams k = params(VehicleModel::kKinematic);
  k.box = curvetrack::InputBox{10.0, 18.0, 0.6};
  Simulator kinematic(k);
  kinematic.begin_step();
  kinematic.set_command(0, 10.0, 0.0);
  kinematic.end_step();
  EXPECT_EQ(kinematic.counters(0).unflyable_commands, 0u);
}

TEST(Simulator, TheShippedHilAirframeHoldsEveryAirspeedOfTheHilBox)
{
  // deploy/params/airframe_hil.yaml: 5 kg, airspeed_min 9.5; the box 10..18 m/s. At both ends of
  // the box the airspeed follows the command and the altitude is held.
  curvetrack::config::ParameterSet ps(SimParams::schema());
  curvetrack::config::apply_params_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/sim_fixed_wing.yaml",
                                        "/sim", ps);
  curvetrack::config::apply_params_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/airframe_hil.yaml", "/sim",
                                        ps);
  SimParams p = SimParams::from(ps);
  p.vehicles = {"/uav1"};
  p.initial_poses = {InitialPose{{0.0, 0.0, 0.0}, 15.0}};
  for (double command : {p.box.v_min, p.box.v_max}) {
    Simulator sim(p);
    double lowest = 1e9;
    curvetrack::aircraft::TruthState last;
    for (int k = 0; k < 1500; ++k) {  // 30 s
      last = sim.begin_step()[0].truth;
      lowest = std::min(lowest, last.z);
      sim.set_command(0, command, 0.0);
      sim.end_step();
    }
    EXPECT_NEAR(last.airspeed, command, 0.3) << command;
    EXPECT_GT(lowest, 97.0) << command;
    EXPECT_EQ(sim.counters(0).unflyable_commands, 0u) << command;
  }
}
