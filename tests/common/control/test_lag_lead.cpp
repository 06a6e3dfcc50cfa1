// The led error of control/lag_lead.hpp: what it leads, and the property it exists for — on a
// first-order heading-rate lag, the led heading integrates the command exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/lag_lead.hpp"

using curvetrack::control::lead_motion;
using curvetrack::control::LedMotion;

TEST(LagLead, NoHorizonIsTheMotionAsItIs)
{
  const LedMotion led = lead_motion({3.0, -4.0, 0.7}, Eigen::Vector2d(10.0, 5.0), 0.3, 0.0);
  EXPECT_DOUBLE_EQ(led.pose.x, 3.0);
  EXPECT_DOUBLE_EQ(led.pose.y, -4.0);
  EXPECT_DOUBLE_EQ(led.pose.psi, 0.7);
  EXPECT_DOUBLE_EQ(led.ground_velocity.x(), 10.0);
  EXPECT_DOUBLE_EQ(led.ground_velocity.y(), 5.0);
}

TEST(LagLead, StraightFlightIsLedAlongTheGroundVelocity)
{
  // Crabbing in wind: the nose (psi) is not the ground track, and the position follows the track.
  const LedMotion led = lead_motion({0.0, 0.0, 0.2}, Eigen::Vector2d(0.0, 15.0), 0.0, 0.4);
  EXPECT_NEAR(led.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(led.pose.y, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(led.pose.psi, 0.2);
}

TEST(LagLead, AConstantRateTurnIsLedAlongItsArc)
{
  // 15 m/s at 0.5 rad/s: a 30 m radius about (0, 30), from the origin heading east.
  const double v = 15.0, r = 0.5, h = 0.5;
  const LedMotion led = lead_motion({0.0, 0.0, 0.0}, Eigen::Vector2d(v, 0.0), r, h);
  const double radius = v / r;
  EXPECT_NEAR(led.pose.x, radius * std::sin(r * h), 0.02);  // the chord at full length: O(h^3) long
  EXPECT_NEAR(led.pose.y, radius * (1.0 - std::cos(r * h)), 0.01);
  EXPECT_DOUBLE_EQ(led.pose.psi, r * h);
  EXPECT_NEAR(led.ground_velocity.x(), v * std::cos(r * h), 1e-12);
  EXPECT_NEAR(led.ground_velocity.y(), v * std::sin(r * h), 1e-12);
}

TEST(LagLead, OnAFirstOrderLagTheLedHeadingIntegratesTheCommand)
{
  // r' = (u - r) / tau, psi' = r, with a command that jumps and sweeps: psi + tau r moves by the
  // integral of u, with no lag, whatever r does meanwhile.
  const double tau = 0.4, dt = 1e-4;
  double psi = 0.1, r = -0.2, integral = 0.0;
  const double z0 = lead_motion({0.0, 0.0, psi}, Eigen::Vector2d(15.0, 0.0), r, tau).pose.psi;
  for (int k = 0; k < 30000; ++k) {  // 3 s
    const double t = k * dt;
    const double u = t < 1.0 ? 0.6 : -0.3 * std::sin(4.0 * t);
    // Midpoint (RK2) steps of the lag and the heading; the command's integral by the same rule.
    const double r_mid = r + 0.5 * dt * (u - r) / tau;
    psi += dt * r_mid;
    r += dt * (u - r_mid) / tau;
    integral += dt * u;
  }
  const double z = lead_motion({0.0, 0.0, psi}, Eigen::Vector2d(15.0, 0.0), r, tau).pose.psi;
  EXPECT_NEAR(z - z0, integral, 1e-3);
  EXPECT_GT(std::abs(psi - 0.1 - integral), 0.1);  // the heading itself lags by far more
}

TEST(LagLead, UnknownRatesAndVelocitiesLeadNothingAndABadHorizonIsRefused)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LedMotion led = lead_motion({1.0, 2.0, 0.5}, Eigen::Vector2d(nan, 3.0), nan, 0.5);
  EXPECT_DOUBLE_EQ(led.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(led.pose.y, 2.0);
  EXPECT_DOUBLE_EQ(led.pose.psi, 0.5);
  EXPECT_THROW(lead_motion({}, Eigen::Vector2d::Zero(), 0.0, -0.1), std::invalid_argument);
  EXPECT_THROW(lead_motion({}, Eigen::Vector2d::Zero(), 0.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}
