// The estimator on simulated sensor data: consistency (NEES) against truth that follows the
// EKF's process model, accuracy (RMSE) on the 6-DOF fixed wing in wind and turbulence, GNSS dropout.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "ekf_test_support.hpp"
#include "estimation/chi_square.hpp"

using namespace curvetrack;
using namespace curvetrack::estimation;
using namespace curvetrack::estimation::testing;

namespace {
EkfParams consistency_params()
{
  EkfParams p;
  p.q_position = 0.001;
  p.q_heading = 1e-6;
  p.q_airspeed = 0.01;
  p.q_yaw_rate = 0.002;
  p.q_wind = 0.001;
  return p;
}
}  // namespace

// NEES (7 dof) inside the two-sided 95% band on >= 90% of the steps after a 5 s start-up,
// with real latencies (GNSS 0.1 s behind 100 Hz IMU, so every fix is fused late).
TEST(EkfOnSimData, NeesInside95PercentBand)
{
  const double lo = chi_square_quantile(0.025, kStateSize), hi = chi_square_quantile(0.975, kStateSize);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const EkfParams p = consistency_params();
    ProcessModelTruth truth(p, seed);
    UnbiasedSensors sensors(seed * 10);
    TrackingEkf ekf(p);
    int inside = 0, total = 0;
    double nees_sum = 0;
    for (int i = 0; i < 6000; ++i) {  // 60 s
      truth.step(0.01);
      const auto t = truth.truth();
      sense_and_fuse(sensors, t, ekf);
      if (t.time < 5.0 || i % 5) continue;
      const auto e = ekf.estimate_at(t.time);
      ASSERT_TRUE(e);
      const StateVector err = error(truth.state(), e->x);
      const double nees = err.dot(e->P.ldlt().solve(err));
      nees_sum += nees;
      inside += nees >= lo && nees <= hi;
      ++total;
    }
    const double fraction = static_cast<double>(inside) / total;
    RecordProperty("nees_fraction_seed_" + std::to_string(seed), std::to_string(fraction));
    RecordProperty("nees_mean_seed_" + std::to_string(seed), std::to_string(nees_sum / total));
    EXPECT_GE(fraction, 0.90) << "seed " << seed << " mean NEES " << nees_sum / total;
    EXPECT_GT(ekf.counters().late_reprocessed, 250u);
    EXPECT_EQ(ekf.counters().too_old_rejected, 0u);
  }
}

// The 6-DOF aircraft in 3 m/s wind and Dryden turbulence flying S-turns, sensors at their
// defaults (with biases), EKF at its defaults. Stated bounds (docs/aircraft.md):
//   light turbulence:    position RMSE < 0.5 m, heading RMSE < 0.01 rad, wind RMSE < 1.0 m/s
//   moderate turbulence: position RMSE < 1.5 m, heading RMSE < 0.01 rad, wind RMSE < 2.5 m/s
// (wind RMSE against the true steady + gust wind, after 30 s).
TEST(EkfOnSimData, PositionRmseOnTheFixedWingBelowBound)
{
  struct Case {
    const char* name;
    aircraft::DrydenParams turbulence;
    double position_bound, wind_bound;
  };
  for (const Case& k : {Case{"light", aircraft::DrydenParams::low_altitude_light(), 0.5, 1.0},
                        Case{"moderate", aircraft::DrydenParams::low_altitude_moderate(), 1.5, 2.5}}) {
    aircraft::FixedWingConfig c;
    c.steady_wind_enu = Eigen::Vector3d(3.0, 0.0, 0.0);
    c.turbulence = k.turbulence;
    c.seed = 4;
    aircraft::FixedWingVehicle plane(c);
    struct {
      aircraft::GnssSensor gnss{aircraft::GnssParams{}, 21};
      aircraft::ImuSensor imu{aircraft::ImuParams{}, 22};
      aircraft::AirspeedSensor airspeed{aircraft::AirspeedParams{}, 23};
    } sensors;
    TrackingEkf ekf;
    double se_pos = 0, se_psi = 0, se_wind = 0;
    int n = 0, n_wind = 0;
    for (int i = 0; i < 6000; ++i) {  // 60 s of S-turns
      const double u_w = 0.25 * std::sin(2 * kPi * i * 0.01 / 20.0);
      plane.step(19.0, u_w, 0.01);
      const auto t = plane.truth();
      sense_and_fuse(sensors, t, ekf);
      if (t.time < 5.0) continue;
      const auto e = ekf.estimate_at(t.time);
      ASSERT_TRUE(e);
      se_pos += std::pow(e->x(kX) - t.x, 2) + std::pow(e->x(kY) - t.y, 2);
      se_psi += std::pow(wrap_angle(e->x(kPsi) - t.psi), 2);
      ++n;
      if (t.time > 30.0) {
        se_wind += std::pow(e->x(kWindX) - t.wind_x, 2) + std::pow(e->x(kWindY) - t.wind_y, 2);
        ++n_wind;
      }
    }
    const double rmse_pos = std::sqrt(se_pos / n), rmse_psi = std::sqrt(se_psi / n);
    const double rmse_wind = std::sqrt(se_wind / n_wind);
    RecordProperty(std::string(k.name) + "_position_rmse", std::to_string(rmse_pos));
    RecordProperty(std::string(k.name) + "_heading_rmse", std::to_string(rmse_psi));
    RecordProperty(std::string(k.name) + "_wind_rmse", std::to_string(rmse_wind));
    RecordProperty(std::string(k.name) + "_outliers", std::to_string(ekf.counters().outliers_rejected));
    EXPECT_LT(rmse_pos, k.position_bound) << k.name;
    EXPECT_LT(rmse_psi, 0.01) << k.name;
    EXPECT_LT(rmse_wind, k.wind_bound) << k.name;
    EXPECT_EQ(ekf.counters().too_old_rejected, 0u);
  }
}

// A 10 s GNSS dropout on the fixed wing: covariance grows, DEGRADED after gnss_timeout, the
// truth stays inside 3 sigma, and the first fix afterwards restores OK.
TEST(EkfOnSimData, GnssDropoutDegradesAndRecovers)
{
  aircraft::FixedWingVehicle plane;
  UnbiasedSensors sensors(5);
  TrackingEkf ekf;
  double var_before = 0;
  bool degraded_seen = false;
  for (int i = 0; i < 3000; ++i) {
    const double t_now = i * 0.01;
    sensors.gnss.set_available(!(t_now >= 10.0 && t_now < 20.0));
    plane.step(19.0, 0.1, 0.01);
    const auto t = plane.truth();
    sense_and_fuse(sensors, t, ekf);
    if (t.time < 0.2) continue;  // the first fix arrives after its 0.1 s latency
    const auto e = ekf.estimate_at(t.time);
    ASSERT_TRUE(e) << t.time;
    if (std::abs(t.time - 9.9) < 0.005) var_before = e->P(kX, kX);
    if (t.time > 10.0 && t.time < 10.9) {
      EXPECT_EQ(e->status, EstimateStatus::kOk) << t.time;
    }
    if (t.time > 11.3 && t.time < 20.0) {
      EXPECT_EQ(e->status, EstimateStatus::kDegraded) << t.time;
      degraded_seen = true;
    }
    if (std::abs(t.time - 19.9) < 0.005) {
      EXPECT_GT(e->P(kX, kX), 20.0 * var_before);
      EXPECT_LT(std::hypot(e->x(kX) - t.x, e->x(kY) - t.y), 3.0 * std::sqrt(e->P(kX, kX) + e->P(kY, kY)));
    }
    if (t.time > 21.0) {
      EXPECT_EQ(e->status, EstimateStatus::kOk) << t.time;
    }
  }
  EXPECT_TRUE(degraded_seen);
  EXPECT_GT(ekf.counters().gnss_no_fix, 40u);
}

// The nose-to-air-velocity angle the EKF uses (from roll and pitch) agrees with the 6-DOF
// model: in a steady calm-air turn, course - yaw = air_heading_offset(roll, pitch).
TEST(EkfOnSimData, AirHeadingOffsetMatchesTheSixDofModel)
{
  aircraft::FixedWingVehicle plane;
  for (double u_w : {0.3, -0.3}) {
    plane.reset(aircraft::ResetState{{0, 0, 0}, 100, 19.0});
    for (int i = 0; i < 1500; ++i) plane.step(19.0, u_w, 0.01);
    const auto t = plane.truth();
    const double course = std::atan2(t.vy, t.vx);
    const double offset = air_heading_offset(t.roll, t.pitch);
    EXPECT_GT(std::abs(offset), 0.05);  // not negligible at 28 deg of bank and alpha ~ 0.2
    EXPECT_NEAR(wrap_angle(course - t.psi), offset, 0.01) << "u_w " << u_w;
  }
}

// Circling crosses psi = +-pi many times: the wrapped heading must not upset the filter.
TEST(EkfOnSimData, CirclingThroughPlusMinusPiStaysAccurate)
{
  aircraft::FixedWingVehicle plane;
  plane.reset(aircraft::ResetState{{0, 0, 3.0}, 100, 19.0});
  UnbiasedSensors sensors(6);
  TrackingEkf ekf;
  double se = 0, max_psi_error = 0;
  int n = 0, wraps = 0;
  double last_psi = 3.0;
  for (int i = 0; i < 4000; ++i) {
    plane.step(19.0, 0.3, 0.01);
    const auto t = plane.truth();
    if (std::abs(t.psi - last_psi) > kPi) ++wraps;
    last_psi = t.psi;
    sense_and_fuse(sensors, t, ekf);
    if (t.time < 2.0) continue;
    const auto e = ekf.estimate_at(t.time);
    ASSERT_TRUE(e);
    se += std::pow(e->x(kX) - t.x, 2) + std::pow(e->x(kY) - t.y, 2);
    max_psi_error = std::max(max_psi_error, std::abs(wrap_angle(e->x(kPsi) - t.psi)));
    EXPECT_GT(e->x(kPsi), -kPi - 1e-12);
    EXPECT_LE(e->x(kPsi), kPi + 1e-12);
    ++n;
  }
  EXPECT_GE(wraps, 2);
  EXPECT_LT(std::sqrt(se / n), 0.5);
  EXPECT_LT(max_psi_error, 0.05);
  EXPECT_LT(ekf.counters().outliers_rejected, 20u);
}
