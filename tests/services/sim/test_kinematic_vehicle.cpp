// The kinematic model (46) as a sim vehicle: exactly the model's RK4 without wind, drift with it,
// the actuator box in front.
#include <gtest/gtest.h>

#include <cmath>

#include "model/kinematic_model.hpp"
#include "sim/kinematic_vehicle.hpp"

using curvetrack::sim::KinematicVehicle;
using curvetrack::sim::KinematicVehicleConfig;

TEST(KinematicVehicle, IsTheKinematicModelExactlyWithoutWind)
{
  KinematicVehicle v;
  v.reset({{10.0, -5.0, 0.3}, 100.0, 19.0});
  curvetrack::model::KinematicModel model;
  curvetrack::PlanarPose p{10.0, -5.0, 0.3};
  for (int k = 0; k < 500; ++k) {
    const double u_v = 18.0 + std::sin(0.01 * k), u_w = 0.2 * std::cos(0.02 * k);
    v.step(u_v, u_w, 0.02);
    p = model.step(p, u_v, u_w, 0.02);
  }
  const auto t = v.truth();
  EXPECT_DOUBLE_EQ(t.x, p.x);
  EXPECT_DOUBLE_EQ(t.y, p.y);
  EXPECT_NEAR(std::remainder(t.psi - p.psi, 2 * M_PI), 0.0, 1e-12);
  EXPECT_NEAR(t.time, 10.0, 1e-9);
  EXPECT_EQ(t.clipped_commands, 0u);
}

TEST(KinematicVehicle, FliesTheClosedFormCircle)
{
  KinematicVehicle v;
  v.reset({{0.0, 0.0, 0.0}, 100.0, 20.0});
  const double omega = 0.2, speed = 20.0, T = 5.0;
  for (int k = 0; k < 250; ++k) v.step(speed, omega, 0.02);
  const auto t = v.truth();
  const double r = speed / omega;
  EXPECT_NEAR(t.x, r * std::sin(omega * T), 1e-6);
  EXPECT_NEAR(t.y, r * (1 - std::cos(omega * T)), 1e-6);
  EXPECT_NEAR(t.psi, omega * T, 1e-9);
  EXPECT_DOUBLE_EQ(t.yaw_rate, omega);
  EXPECT_DOUBLE_EQ(t.airspeed, speed);
}

TEST(KinematicVehicle, SteadyWindDriftsTheVehicleOverGround)
{
  KinematicVehicleConfig c;
  c.steady_wind_enu = Eigen::Vector3d(2.0, -1.0, 0.0);
  KinematicVehicle v(c);
  v.reset({{0.0, 0.0, M_PI / 2}, 100.0, 19.0});
  for (int k = 0; k < 100; ++k) v.step(19.0, 0.0, 0.02);
  const auto t = v.truth();
  EXPECT_NEAR(t.x, 2.0 * 2.0, 1e-9);
  EXPECT_NEAR(t.y, 19.0 * 2.0 - 1.0 * 2.0, 1e-9);
  EXPECT_NEAR(t.vx, 2.0, 1e-9);
  EXPECT_NEAR(t.vy, 18.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.wind_x, 2.0);
}

TEST(KinematicVehicle, DrydenGustsAreSeededAndReproducible)
{
  KinematicVehicleConfig c;
  c.turbulence = curvetrack::aircraft::DrydenParams::low_altitude_moderate();
  c.seed = 5;
  KinematicVehicle a(c), b(c);
  c.seed = 6;
  KinematicVehicle other(c);
  for (auto* v : {&a, &b, &other}) v->reset({{0.0, 0.0, 0.0}, 100.0, 19.0});
  double spread = 0.0;
  for (int k = 0; k < 500; ++k) {
    for (auto* v : {&a, &b, &other}) v->step(19.0, 0.05, 0.02);
    spread = std::max(spread, std::abs(a.truth().wind_x - other.truth().wind_x));
  }
  EXPECT_EQ(a.truth().x, b.truth().x);
  EXPECT_EQ(a.truth().wind_y, b.truth().wind_y);
  EXPECT_GT(spread, 0.1) << "another seed, other gusts";
}

TEST(KinematicVehicle, CommandsOutsideTheBoxAreClippedAndCounted)
{
  KinematicVehicle v;  // box 14..24 m/s, |w| <= 0.6
  v.reset({});
  v.step(30.0, -2.0, 0.02);
  auto t = v.truth();
  EXPECT_DOUBLE_EQ(t.u_v, 24.0);
  EXPECT_DOUBLE_EQ(t.u_w, -0.6);
  EXPECT_EQ(t.clipped_commands, 1u);
  v.step(20.0, 0.1, 0.02);
  EXPECT_EQ(v.truth().clipped_commands, 1u);
  EXPECT_THROW(v.reset({{NAN, 0.0, 0.0}, 100.0, 19.0}), std::invalid_argument);
}

TEST(KinematicVehicle, LaggedRatesFollowTheCommandAsFirstOrderResponses)
{
  KinematicVehicleConfig c;
  c.heading_rate_lag = 0.4;
  c.airspeed_lag = 0.9;
  KinematicVehicle v(c);
  v.reset({{0.0, 0.0, 0.0}, 100.0, 15.0});
  // A heading-rate step of 0.3 rad/s and an airspeed step to 17 m/s, held for one second.
  for (int k = 0; k < 50; ++k) v.step(17.0, 0.3, 0.02);
  auto t = v.truth();
  EXPECT_NEAR(t.yaw_rate, 0.3 * (1.0 - std::exp(-1.0 / 0.4)), 1e-9);
  EXPECT_NEAR(t.airspeed, 17.0 - 2.0 * std::exp(-1.0 / 0.9), 1e-9);
  // The heading is the rate's integral: 0.3 (T - tau (1 - e^{-T/tau})).
  EXPECT_NEAR(t.psi, 0.3 * (1.0 - 0.4 * (1.0 - std::exp(-1.0 / 0.4))), 1e-6);
  // Long after the step: the command itself, as without lags.
  for (int k = 0; k < 1000; ++k) v.step(17.0, 0.3, 0.02);
  t = v.truth();
  EXPECT_NEAR(t.yaw_rate, 0.3, 1e-9);
  EXPECT_NEAR(t.airspeed, 17.0, 1e-9);
  // A reset starts from rest at the pose's airspeed.
  v.reset({{0.0, 0.0, 0.0}, 100.0, 15.0});
  v.step(15.0, 0.3, 0.02);
  EXPECT_LT(v.truth().yaw_rate, 0.3 * 0.05);
  c.heading_rate_lag = -1.0;
  EXPECT_THROW(KinematicVehicle{c}, std::invalid_argument);
}
