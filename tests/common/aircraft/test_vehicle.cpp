#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "aircraft/fixed_wing_vehicle.hpp"

using namespace curvetrack::aircraft;

TEST(CommandLimiter, ClipsAndCountsCommandsOutsideTheBox)
{
  curvetrack::InputBox box;  // 14..24 m/s, |w| <= 0.6
  CommandLimiter lim(box);
  auto [v, w] = lim.apply(19.0, 0.1);
  EXPECT_EQ(v, 19.0);
  EXPECT_EQ(w, 0.1);
  EXPECT_EQ(lim.clipped(), 0u);
  std::tie(v, w) = lim.apply(30.0, -1.0);
  EXPECT_EQ(v, 24.0);
  EXPECT_EQ(w, -0.6);
  EXPECT_EQ(lim.clipped(), 1u);
  std::tie(v, w) = lim.apply(NAN, 0.0);  // non-finite: last valid command, counted apart
  EXPECT_EQ(v, 24.0);
  EXPECT_EQ(lim.non_finite(), 1u);
  EXPECT_EQ(lim.clipped(), 1u);
}

TEST(CommandLimiter, InvalidBoxThrows)
{
  curvetrack::InputBox box;
  box.v_max = box.v_min;
  EXPECT_THROW(CommandLimiter{box}, std::invalid_argument);
}

TEST(FixedWingVehicle, ClippedCommandsReachTruth)
{
  std::unique_ptr<SimulatedVehicle> v = std::make_unique<FixedWingVehicle>();
  v->reset(ResetState{{0, 0, 0}, 100, 19});
  v->step(19.0, 0.0, 0.01);
  EXPECT_EQ(v->truth().clipped_commands, 0u);
  v->step(40.0, 2.0, 0.01);
  EXPECT_EQ(v->truth().clipped_commands, 1u);
  EXPECT_EQ(v->truth().u_v, 24.0);
  EXPECT_EQ(v->truth().u_w, 0.6);
  v->step(NAN, 0.0, 0.01);  // never crashes
  EXPECT_TRUE(std::isfinite(v->truth().x));
}

TEST(FixedWingVehicle, ResetPutsItAtThePoseInTrim)
{
  FixedWingVehicle v;
  v.reset(ResetState{{50, -30, 2.0}, 80, 22.0});
  const TruthState t = v.truth();
  EXPECT_EQ(t.time, 0.0);
  EXPECT_NEAR(t.x, 50, 1e-12);
  EXPECT_NEAR(t.y, -30, 1e-12);
  EXPECT_NEAR(t.z, 80, 1e-12);
  EXPECT_NEAR(t.psi, 2.0, 1e-12);
  EXPECT_NEAR(t.airspeed, 22.0, 1e-9);
  EXPECT_NEAR(t.vx, 22.0 * std::cos(2.0), 1e-9);
  EXPECT_NEAR(t.vy, 22.0 * std::sin(2.0), 1e-9);
  EXPECT_THROW(v.reset(ResetState{{NAN, 0, 0}, 0, 19}), std::invalid_argument);
}

TEST(FixedWingVehicle, StepSizeSubdivision)
{
  // One 0.1 s step equals ten 0.01 s steps (same sub-steps).
  FixedWingVehicle a, b;
  a.step(20.0, 0.2, 0.1);
  for (int i = 0; i < 10; ++i) b.step(20.0, 0.2, 0.01);
  EXPECT_NEAR(a.truth().x, b.truth().x, 1e-9);
  EXPECT_NEAR(a.truth().psi, b.truth().psi, 1e-9);
  EXPECT_THROW(a.step(19.0, 0.0, -0.01), std::invalid_argument);
}
