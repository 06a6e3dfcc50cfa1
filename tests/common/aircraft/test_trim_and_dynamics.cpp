#include <gtest/gtest.h>

#include <cmath>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "aircraft/trim.hpp"

using namespace curvetrack::aircraft;

TEST(AircraftParams, PublishedAerosondeSetIsValid)
{
  const AircraftParams p = aerosonde_2012();
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.mass, 13.5);
  EXPECT_NEAR(p.aspect_ratio(), 2.8956 * 2.8956 / 0.55, 1e-12);
}

TEST(AircraftParams, BadValuesThrow)
{
  AircraftParams p = aerosonde_2012();
  p.mass = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = aerosonde_2012();
  p.Jxz = 2.0;  // not positive definite
  EXPECT_THROW(FixedWingDynamics{p}, std::invalid_argument);
  p = aerosonde_2012();
  p.C_L_alpha = NAN;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(Trim, LevelFlightAt19MetresPerSecondExists)
{
  const FixedWingDynamics model(aerosonde_2012());
  const TrimResult t = trim_level_flight(model, 19.0);
  ASSERT_TRUE(t.feasible) << t.why_infeasible;
  EXPECT_LT(t.residual, 1e-8);
  EXPECT_GT(t.alpha, 0.0);
  EXPECT_LT(t.alpha, model.params().alpha0 - 0.1);
  EXPECT_GT(t.surfaces.throttle, 0.0);
  EXPECT_LT(t.surfaces.throttle, 1.0);
  EXPECT_LT(std::abs(t.surfaces.elevator), model.params().elevator_limit);
  // Lift balances weight: L = 1/2 rho V^2 S C_L (alpha, delta_e) ~ m g (thrust along the body adds a little).
  const auto& p = model.params();
  const double CL = model.lift_coefficient(t.alpha) + p.C_L_delta_e * t.surfaces.elevator;
  const double lift = 0.5 * p.rho * 19.0 * 19.0 * p.S_wing * CL;
  EXPECT_NEAR(lift / (p.mass * p.gravity), 1.0, 0.1);
}

TEST(Trim, BelowStallIsReportedInfeasible)
{
  const FixedWingDynamics model(aerosonde_2012());
  EXPECT_FALSE(trim_level_flight(model, 12.0).feasible);
  EXPECT_FALSE(trim_level_flight(model, NAN).feasible);
  EXPECT_TRUE(trim_level_flight(model, 15.0).feasible);
  EXPECT_TRUE(trim_level_flight(model, 24.0).feasible);
}

TEST(Trim, OpenLoopTrimHoldsAltitudeAndSpeedFor10Seconds)
{
  FixedWingVehicle v;
  for (double psi : {0.0, 1.0, -2.5}) {
    v.reset(ResetState{{10.0, -20.0, psi}, 120.0, 19.0});
    const ControlSurfaces trim = v.reset_trim().surfaces;
    v.step_open_loop(trim, 10.0);
    const TruthState t = v.truth();
    EXPECT_NEAR(t.time, 10.0, 1e-9);
    EXPECT_NEAR(t.z, 120.0, 0.5) << "psi " << psi;
    EXPECT_NEAR(t.airspeed, 19.0, 0.1);
    EXPECT_NEAR(t.psi, psi, 0.01);
    EXPECT_NEAR(std::hypot(t.x - 10.0, t.y + 20.0), 190.0, 1.0);
    // Straight along the ENU heading.
    EXPECT_NEAR(std::atan2(t.y + 20.0, t.x - 10.0), psi, 0.01);
  }
}

TEST(Trim, OpenLoopOffTrimElevatorDoesNotHoldAltitude)
{
  // The test above can fail: a wrong trim drifts.
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0}, 100, 19.0});
  ControlSurfaces off = v.reset_trim().surfaces;
  off.elevator += 0.05;
  v.step_open_loop(off, 10.0);
  EXPECT_GT(std::abs(v.truth().z - 100.0), 2.0);
}

TEST(Dynamics, QuaternionEulerRoundTrip)
{
  RigidBodyState s;
  s.set_euler(0.3, -0.2, 2.0);
  const Eigen::Vector3d e = s.euler();
  EXPECT_NEAR(e(0), 0.3, 1e-12);
  EXPECT_NEAR(e(1), -0.2, 1e-12);
  EXPECT_NEAR(e(2), 2.0, 1e-12);
  EXPECT_NEAR((s.rotation() * s.rotation().transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(Dynamics, FreeFallWithoutAirAcceleratesAtG)
{
  AircraftParams p = aerosonde_2012();
  p.rho = 1e-9;  // practically no air
  const FixedWingDynamics m(p);
  RigidBodyState s;
  s.velocity_body << 1.0, 0, 0;
  for (int i = 0; i < 100; ++i) s = m.step(s, ControlSurfaces{}, Eigen::Vector3d::Zero(), 0.01);
  EXPECT_NEAR(s.position_ned(2), 0.5 * 9.81, 1e-3);  // down is +z in NED
}
