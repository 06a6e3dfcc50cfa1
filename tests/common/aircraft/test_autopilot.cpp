#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "step_metrics.hpp"

using namespace curvetrack::aircraft;
using curvetrack::aircraft::testing::step_metrics;

namespace {
constexpr double kDt = 0.01;
}

TEST(Autopilot, GainsFollowTheBookDesignRules)
{
  FixedWingVehicle v;
  const AutopilotGains& g = v.autopilot().gains();
  const AutopilotParams& ap = v.autopilot().params();
  const auto& p = v.model().params();
  // kp_phi = delta_a_max / e_phi_max, omega_n = sqrt(|a_phi2| kp), kd from zeta (eq. 6.5-6.7).
  EXPECT_NEAR(g.kp_roll, p.aileron_limit / ap.roll_error_max, 1e-12);
  EXPECT_NEAR(2 * ap.roll_zeta * g.roll_wn, g.a_phi1 + g.a_phi2 * g.kd_roll, 1e-9);
  EXPECT_GT(g.a_phi1, 0);
  EXPECT_GT(g.a_phi2, 0);
  // Pitch: a_theta3 < 0 for the book's elevator sign, so kp_theta < 0; DC gain in (0, 1).
  EXPECT_LT(g.a_theta3, 0);
  EXPECT_LT(g.kp_pitch, 0);
  EXPECT_GT(g.pitch_dc_gain, 0.5);
  EXPECT_LT(g.pitch_dc_gain, 1.0);
  EXPECT_NEAR(g.altitude_wn * ap.altitude_separation, g.pitch_wn, 1e-12);
  EXPECT_GT(g.kp_airspeed, 0);
  EXPECT_GT(g.ki_airspeed, 0);
}

TEST(Autopilot, BadParametersThrow)
{
  FixedWingConfig c;
  c.autopilot.bank_limit = 0;
  EXPECT_THROW(FixedWingVehicle{c}, std::invalid_argument);
  c = FixedWingConfig{};
  c.autopilot.design_airspeed = 10.0;  // below stall: no trim to design at
  EXPECT_THROW(FixedWingVehicle{c}, std::invalid_argument);
}

// Steady coordinated turn: psi_dot = g tan(phi) / V within 5%, sideslip small, altitude held.
TEST(Autopilot, CoordinatedTurnRateMatchesBankAngle)
{
  FixedWingVehicle v;
  for (double bank_deg : {15.0, 30.0, -40.0}) {
    v.reset(ResetState{{0, 0, 0}, 100, 19.0});
    AutopilotCommand cmd;
    cmd.airspeed = 19.0;
    cmd.altitude = 100.0;
    cmd.roll = bank_deg * M_PI / 180.0;
    v.step_autopilot(cmd, 20.0);
    double yaw_rate = 0, airspeed = 0, beta = 0;
    const int n = 500;
    for (int i = 0; i < n; ++i) {
      v.step_autopilot(cmd, kDt);
      yaw_rate += v.truth().yaw_rate / n;
      airspeed += v.truth().airspeed / n;
      beta = std::max(beta, std::abs(v.air_data().beta));
    }
    // ENU yaw rate: a right bank (phi > 0) turns clockwise, psi_ENU decreasing.
    const double expected = -9.81 * std::tan(*cmd.roll) / airspeed;
    EXPECT_NEAR(yaw_rate / expected, 1.0, 0.05) << "bank " << bank_deg;
    EXPECT_NEAR(v.truth().roll, *cmd.roll, 0.02);
    EXPECT_LT(beta, 0.02);
    EXPECT_NEAR(v.truth().z, 100.0, 1.0);
  }
}

// Heading convention: a positive u_w turns counter-clockwise in ENU (psi increases, a
// vehicle heading east drifts north); a negative one clockwise.
TEST(Autopilot, PositiveHeadingRateCommandTurnsCounterClockwise)
{
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0.0}, 100, 19.0});
  for (int i = 0; i < 200; ++i) v.step(19.0, 0.2, kDt);
  EXPECT_GT(v.truth().psi, 0.2);
  EXPECT_GT(v.truth().y, 1.0);
  EXPECT_GT(v.truth().yaw_rate, 0.15);
  EXPECT_LT(v.truth().roll, 0.0);  // left wing down

  v.reset(ResetState{{0, 0, M_PI / 2}, 100, 19.0});  // heading north
  for (int i = 0; i < 200; ++i) v.step(19.0, -0.2, kDt);
  EXPECT_LT(v.truth().psi, M_PI / 2 - 0.2);
  EXPECT_GT(v.truth().x, 1.0);  // turned right, towards east
}

// The documented step responses (docs/aircraft.md): heading rate 0 -> 0.2 rad/s and
// airspeed 19 -> 22 m/s, with the bounds documented there.
TEST(Autopilot, HeadingRateStepSettlesWithinDocumentedBounds)
{
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0}, 100, 19.0});
  std::vector<double> rate;
  double max_altitude_error = 0, max_speed_error = 0;
  for (int i = 0; i < 1000; ++i) {
    v.step(19.0, 0.2, kDt);
    rate.push_back(v.truth().yaw_rate);
    max_altitude_error = std::max(max_altitude_error, std::abs(v.truth().z - 100.0));
    max_speed_error = std::max(max_speed_error, std::abs(v.truth().airspeed - 19.0));
  }
  const auto m = step_metrics(rate, kDt, 0.0, 0.2, 0.05);
  RecordProperty("rise_time", std::to_string(m.rise_time));
  RecordProperty("settling_time_5pct", std::to_string(m.settling_time));
  RecordProperty("overshoot", std::to_string(m.overshoot));
  EXPECT_LT(m.rise_time, 1.0);
  EXPECT_LT(m.settling_time, 3.0);
  EXPECT_LT(m.overshoot, 0.15);
  EXPECT_NEAR(rate.back(), 0.2, 0.01);
  EXPECT_LT(max_altitude_error, 1.0);
  EXPECT_LT(max_speed_error, 0.5);
}

TEST(Autopilot, AirspeedStepSettlesWithinDocumentedBounds)
{
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0}, 100, 19.0});
  std::vector<double> speed;
  double max_altitude_error = 0;
  for (int i = 0; i < 1500; ++i) {
    v.step(22.0, 0.0, kDt);
    speed.push_back(v.truth().airspeed);
    max_altitude_error = std::max(max_altitude_error, std::abs(v.truth().z - 100.0));
  }
  const auto m = step_metrics(speed, kDt, 19.0, 22.0, 0.05);
  RecordProperty("rise_time", std::to_string(m.rise_time));
  RecordProperty("settling_time_5pct", std::to_string(m.settling_time));
  RecordProperty("overshoot", std::to_string(m.overshoot));
  EXPECT_LT(m.rise_time, 1.5);
  EXPECT_LT(m.settling_time, 6.0);
  EXPECT_LT(m.overshoot, 0.15);
  EXPECT_LT(max_altitude_error, 2.0);
  EXPECT_NEAR(speed.back(), 22.0, 0.05);
}

TEST(Autopilot, BankLimitCapsTheTurnRate)
{
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0}, 100, 19.0});
  for (int i = 0; i < 1500; ++i) v.step(19.0, 0.6, kDt);  // needs 49 deg of bank at 19 m/s
  EXPECT_LE(std::abs(v.truth().roll), v.autopilot().params().bank_limit + 0.02);
  const double max_rate = 9.81 * std::tan(v.autopilot().params().bank_limit) / 19.0;
  EXPECT_LT(v.truth().yaw_rate, max_rate * 1.05);
  EXPECT_GT(v.truth().yaw_rate, max_rate * 0.85);
}

// The input box allows 14 m/s, below what the 2012 Aerosonde can hold level (minimum trim
// 14.5 m/s): the autopilot raises the command to airspeed_min and its alpha limit keeps the
// wing from stalling, so altitude is still held.
TEST(Autopilot, SlowestBoxCommandDoesNotStall)
{
  FixedWingVehicle v;
  v.reset(ResetState{{0, 0, 0}, 100, 19.0});
  double max_alpha = 0, max_altitude_error = 0;
  for (int i = 0; i < 2000; ++i) {
    v.step(14.0, 0.0, kDt);
    max_alpha = std::max(max_alpha, v.air_data().alpha);
    max_altitude_error = std::max(max_altitude_error, std::abs(v.truth().z - 100.0));
  }
  EXPECT_LE(max_alpha, v.autopilot().params().alpha_limit + 0.02);
  EXPECT_LT(max_alpha, v.model().params().alpha0);
  EXPECT_LT(max_altitude_error, 3.0);
  EXPECT_NEAR(v.truth().airspeed, v.autopilot().params().airspeed_min, 0.2);
}
