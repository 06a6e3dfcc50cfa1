// The sim's parameters: defaults, the cross-key checks, and errors that name the key.
#include <gtest/gtest.h>

#include "config/parameter_set.hpp"
#include "config/params_file.hpp"
#include "core/input_error.hpp"
#include "sim/sim_params.hpp"

using curvetrack::InputError;
using curvetrack::config::Origin;
using curvetrack::config::ParameterSet;
using curvetrack::sim::SimParams;

TEST(SimParams, DefaultsAreAValidRealtimeKinematicSim)
{
  ParameterSet p(SimParams::schema());
  const SimParams s = SimParams::from(p);
  EXPECT_EQ(s.mode, curvetrack::sim::SimMode::kRealtime);
  EXPECT_EQ(s.model, curvetrack::sim::VehicleModel::kKinematic);
  EXPECT_EQ(s.dt_ns(), 20'000'000);
  EXPECT_EQ(s.initial_poses.size(), 1u);
  EXPECT_DOUBLE_EQ(s.gnss.latency, 0.1);
}

TEST(SimParams, ReadsVehiclesSensorsAndWind)
{
  ParameterSet p(SimParams::schema());
  const Origin o{"sim.yaml", 3};
  p.set("vehicles", std::vector<std::string>{"uav1", "/uav2"}, o);
  p.set("initial_poses", std::vector<double>{0, 0, 0, 19, 100, 0, 1.5, 20}, o);
  p.set("mode", std::string("lockstep"), o);
  p.set("model", std::string("fixed_wing"), o);
  p.set("wind.gusts", std::string("moderate"), o);
  p.set("wind.steady", std::vector<double>{2.0, -1.0}, o);
  p.set("gnss.rate", 10.0, o);
  p.set("gnss.position.white_std", 0.8, o);
  const SimParams s = SimParams::from(p);
  ASSERT_EQ(s.vehicles, (std::vector<std::string>{"/uav1", "/uav2"}));
  EXPECT_DOUBLE_EQ(s.initial_pose(1).pose.x, 100.0);
  EXPECT_EQ(s.gusts, curvetrack::sim::GustLevel::kModerate);
  EXPECT_DOUBLE_EQ(s.steady_wind(1), -1.0);
  EXPECT_DOUBLE_EQ(s.gnss.rate, 10.0);
  EXPECT_DOUBLE_EQ(s.gnss.position.white_std, 0.8);
}

TEST(SimParams, CrossKeyMistakesNameTheKeyAndFile)
{
  ParameterSet p(SimParams::schema());
  const Origin o{"sim.yaml", 7};
  p.set("vehicles", std::vector<std::string>{"/uav1", "/uav2", "/uav3"}, o);
  p.set("initial_poses", std::vector<double>{0, 0, 0, 19, 1, 1, 1, 19}, o);
  try {
    SimParams::from(p);
    FAIL() << "2 poses for 3 vehicles accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial_poses"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sim.yaml"), std::string::npos) << e.what();
  }
  ParameterSet dup(SimParams::schema());
  dup.set("vehicles", std::vector<std::string>{"/uav1", "uav1"}, o);
  EXPECT_THROW(SimParams::from(dup), InputError);
  ParameterSet box(SimParams::schema());
  box.set("box.v_max", 10.0, o);
  EXPECT_THROW(SimParams::from(box), InputError);
  ParameterSet bad_enum(SimParams::schema());
  EXPECT_THROW(bad_enum.set("model", std::string("glider"), o), InputError);
}

TEST(SimParams, TheFloorMustLieBelowTheFlightAltitude)
{
  const Origin o{"sim.yaml", 3};
  ParameterSet p(SimParams::schema());
  p.set("floor_altitude", 150.0, o);
  try {
    SimParams::from(p);
    FAIL() << "a floor above the altitude was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.yaml:3: floor_altitude"), std::string::npos) << e.what();
  }
  ParameterSet q(SimParams::schema());
  q.set("fixed_wing.airspeed_max", 10.0, o);
  EXPECT_THROW(SimParams::from(q), InputError);
  ParameterSet r(SimParams::schema());
  r.set("recorder_topics", std::vector<std::string>{"/uav1/sim/truth"}, o);
  EXPECT_THROW(SimParams::from(r), InputError);
}

TEST(SimParams, TheDeployedParamsFilesLoad)
{
  for (const char* file : {"sim_kinematic.yaml", "sim_fixed_wing.yaml"}) {
    ParameterSet p(SimParams::schema());
    curvetrack::config::apply_params_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/" + file, "/sim", p);
    const SimParams s = SimParams::from(p);
    EXPECT_EQ(s.mode, curvetrack::sim::SimMode::kLockstep) << file;
  }
}

// The sim warns when the autopilot's airspeed floor lies below the airframe's slowest level trim.
TEST(SimParams, AnAirspeedFloorBelowTheSlowestLevelTrimIsKnown)
{
  SimParams p;
  p.model = curvetrack::sim::VehicleModel::kFixedWing;
  p.airspeed_min = 9.5;
  p.airspeed_max = 30.0;
  p.mass = 0.0;  // the published 13.5 kg: it trims from 14.5 m/s
  const auto slowest = p.slowest_level_trim_above_min();
  ASSERT_TRUE(slowest.has_value());
  EXPECT_GT(*slowest, 14.0);
  EXPECT_LT(*slowest, 15.0);
  p.airspeed_min = 16.0;  // the shipped 13.5 kg floor
  EXPECT_FALSE(p.slowest_level_trim_above_min().has_value());
  p.airspeed_min = 9.5;
  p.mass = 5.0;  // deploy/params/airframe_hil.yaml: trims from 8.85 m/s
  EXPECT_FALSE(p.slowest_level_trim_above_min().has_value());
  p.model = curvetrack::sim::VehicleModel::kKinematic;
  p.mass = 0.0;
  EXPECT_FALSE(p.slowest_level_trim_above_min().has_value());
}
