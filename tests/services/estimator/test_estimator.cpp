// The estimator's logic on the sim's own sensor streams (no DDS): it tracks truth, reports a GNSS
// dropout as DEGRADED, restarts at an episode, counts late / too-old / outlier measurements; and
// its parameters refuse a lockstep mode without sim time.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>

#include "config/parameter_set.hpp"
#include "config/params_file.hpp"
#include "core/input_error.hpp"
#include "estimation/chi_square.hpp"
#include "estimation/vehicle_state_message.hpp"
#include "estimator/estimator.hpp"
#include "estimator/estimator_messages.hpp"
#include "estimator/estimator_params.hpp"
#include "sim/sim.hpp"

using namespace curvetrack;
using estimation::EstimateStatus;
using estimator::Estimator;

namespace {

estimation::GnssMeasurement to_measurement(const aircraft::GnssSample& s)
{
  estimation::GnssMeasurement m;
  m.stamp = s.stamp;
  m.fix = s.fix;
  m.x = s.x;
  m.y = s.y;
  m.vx = s.vx;
  m.vy = s.vy;
  m.position_std = s.position_std;
  m.velocity_std = s.velocity_std;
  return m;
}

estimation::ImuMeasurement to_measurement(const aircraft::ImuSample& s)
{
  estimation::ImuMeasurement m;
  m.stamp = s.stamp;
  m.heading = s.heading;
  m.yaw_rate = s.yaw_rate;
  m.heading_std = s.heading_std;
  m.yaw_rate_std = s.yaw_rate_std;
  m.roll = s.roll;
  m.pitch = s.pitch;
  return m;
}

estimation::AirspeedMeasurement to_measurement(const aircraft::AirspeedSample& s)
{
  return {s.stamp, s.airspeed, s.airspeed_std};
}

// Flies the sim in lockstep with the estimator as the node would: sensors released by t_k are
// fed, then the state at t_k is taken. gnss_off(t) drops GNSS samples (a dropout).
struct Flight {
  sim::Simulator sim;
  Estimator est;
  std::vector<estimation::VehicleEstimate> states;
  std::vector<aircraft::TruthState> truth;

  explicit Flight(sim::SimParams p) : sim(std::move(p)) {}

  template <class DropGnss>
  void fly(int steps, DropGnss gnss_off)
  {
    for (int k = 0; k < steps; ++k) {
      const auto out = sim.begin_step();
      const double t = static_cast<double>(sim.time_ns()) * 1e-9;
      for (const auto& g : out[0].gnss)
        if (!gnss_off(g.stamp)) est.on_gnss(to_measurement(g));
      for (const auto& i : out[0].imu) est.on_imu(to_measurement(i));
      for (const auto& a : out[0].airspeed) est.on_airspeed(to_measurement(a));
      states.push_back(est.state_at(sim.time_ns()));
      truth.push_back(out[0].truth);
      sim.set_command(0, 19.0 + 2.0 * std::sin(0.3 * t), 0.2 * std::sin(0.25 * t));
      sim.end_step();
    }
  }
  void fly(int steps)
  {
    fly(steps, [](double) { return false; });
  }
};

sim::SimParams fixed_wing_in_light_gusts()
{
  sim::SimParams p;
  p.model = sim::VehicleModel::kFixedWing;
  p.gusts = sim::GustLevel::kLight;
  p.vehicles = {"/uav1"};
  p.seed = 4;
  return p;
}

double position_rmse(const Flight& f, std::size_t from, std::size_t to)
{
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k)
    sum += std::pow(f.states[k].pose.x - f.truth[k].x, 2) + std::pow(f.states[k].pose.y - f.truth[k].y, 2);
  return std::sqrt(sum / static_cast<double>(to - from));
}

}  // namespace

TEST(Estimator, TracksTheFixedWingInGustsFromTheSimsSensors)
{
  Flight f(fixed_wing_in_light_gusts());
  f.fly(3000);  // 60 s
  EXPECT_EQ(f.states.front().status, EstimateStatus::kInitializing) << "nothing before the first fix";
  EXPECT_GT(f.states.front().covariance[0], 1e5);
  const double rmse = position_rmse(f, 150, f.states.size());
  EXPECT_LT(rmse, 0.75) << "GNSS noise is 0.5 m per axis";
  int ok = 0;
  for (std::size_t k = 150; k < f.states.size(); ++k) ok += f.states[k].status == EstimateStatus::kOk;
  EXPECT_GE(ok, static_cast<int>((f.states.size() - 150) * 99 / 100));
  // Consistency: the position NEES (2 dof) inside the two-sided 95 % band on >= 90 % of steps.
  const double lo = estimation::chi_square_quantile(0.025, 2), hi = estimation::chi_square_quantile(0.975, 2);
  int inside = 0, n = 0;
  for (std::size_t k = 150; k < f.states.size(); ++k) {
    const auto& s = f.states[k];
    Eigen::Matrix2d P;
    P << s.covariance[0], s.covariance[1], s.covariance[7], s.covariance[8];
    const Eigen::Vector2d e(s.pose.x - f.truth[k].x, s.pose.y - f.truth[k].y);
    const double nees = e.dot(P.ldlt().solve(e));
    inside += nees >= lo && nees <= hi;
    ++n;
  }
  std::cout << "position RMSE " << rmse << " m, NEES inside the 95 % band on " << 100.0 * inside / n << " % of steps\n";
  EXPECT_GE(inside, n * 90 / 100);
  EXPECT_GT(f.est.counters().gnss_accepted, 250u);
  EXPECT_GT(f.est.counters().imu_accepted, 2900u);
}

TEST(Estimator, GnssDropoutIsDegradedWithGrowingCovarianceAndRecovers)
{
  Flight f(fixed_wing_in_light_gusts());
  f.fly(1500, [](double stamp) { return stamp > 20.0 && stamp < 25.0; });
  auto at = [&](double t) { return f.states[static_cast<std::size_t>(std::lround(t / 0.02))]; };
  EXPECT_EQ(at(19.0).status, EstimateStatus::kOk);
  EXPECT_EQ(at(22.0).status, EstimateStatus::kDegraded);
  EXPECT_EQ(at(25.0).status, EstimateStatus::kDegraded);
  EXPECT_GT(at(25.0).covariance[0], 4.0 * at(19.0).covariance[0]) << "position variance grows in the dropout";
  EXPECT_EQ(at(28.0).status, EstimateStatus::kOk) << "back once fixes return";
  EXPECT_LT(std::hypot(at(28.0).pose.x - f.truth[1400].x, at(28.0).pose.y - f.truth[1400].y), 3.0);
  EXPECT_GT(f.est.counters().degraded_states, 0u);
}

TEST(Estimator, AnEpisodeRestartsTheFilterAndDropsOlderMeasurements)
{
  Flight f(fixed_wing_in_light_gusts());
  f.fly(250);
  ASSERT_EQ(f.states.back().status, EstimateStatus::kOk);
  f.est.on_episode_start(5.0);
  EXPECT_EQ(f.est.state_at(5'000'000'000).status, EstimateStatus::kInitializing);
  estimation::GnssMeasurement old;
  old.stamp = 4.9;
  old.x = 1.0;
  f.est.on_gnss(old);
  EXPECT_EQ(f.est.counters().before_episode, 1u);
  EXPECT_FALSE(f.est.ekf().initialized());
  EXPECT_EQ(f.est.counters().episodes, 1u);
  f.est.on_episode_start(5.0);  // the latched sample again
  EXPECT_EQ(f.est.counters().episodes, 1u);
}

TEST(Estimator, LateTooOldOutlierAndInvalidMeasurementsAreCounted)
{
  Flight f(fixed_wing_in_light_gusts());
  f.fly(500);  // to t = 10 s
  const auto before = f.est.counters();
  const auto truth = f.truth.back();
  estimation::GnssMeasurement g;
  g.stamp = 9.5;  // within the 1 s history: fused late
  g.x = f.truth[475].x;
  g.y = f.truth[475].y;
  g.vx = f.truth[475].vx;
  g.vy = f.truth[475].vy;
  g.position_std = 0.5;
  g.velocity_std = 0.1;
  EXPECT_EQ(f.est.on_gnss(g), estimation::Outcome::kFusedLate);
  g.stamp = 5.0;  // beyond the history
  EXPECT_EQ(f.est.on_gnss(g), estimation::Outcome::kTooOld);
  g.stamp = 9.98;
  g.x = truth.x + 200.0;  // an outlier
  g.y = truth.y;
  EXPECT_EQ(f.est.on_gnss(g), estimation::Outcome::kOutlier);
  g.x = NAN;
  EXPECT_EQ(f.est.on_gnss(g), estimation::Outcome::kInvalid);
  const auto& c = f.est.counters();
  EXPECT_EQ(c.late_fused, before.late_fused + 1);
  EXPECT_EQ(c.too_old_rejected, before.too_old_rejected + 1);
  EXPECT_EQ(c.outliers_rejected, before.outliers_rejected + 1);
  EXPECT_EQ(c.invalid_rejected, before.invalid_rejected + 1);
}

// Re-initialisations are their own outcome: counted as such, neither accepted nor outliers.
TEST(Estimator, ReinitialisationsAreCountedPerSensorNotAsOutliers)
{
  estimation::EkfParams p;
  p.q_yaw_rate = 0.2;  // so that the filter cannot follow the yaw-rate step below by itself
  Estimator est(p);
  auto gnss = [](double t, double dx) {
    estimation::GnssMeasurement g;
    g.stamp = t;
    g.x = 20.0 * t + dx;
    g.vx = 20.0;
    g.position_std = 0.5;
    g.velocity_std = 0.1;
    return g;
  };
  auto imu = [](double t, double heading, double rate) {
    estimation::ImuMeasurement m;
    m.stamp = t;
    m.heading = heading;
    m.yaw_rate = rate;
    m.heading_std = 0.01;
    m.yaw_rate_std = 0.005;
    return m;
  };
  est.on_imu(imu(0.0, 0.0, 0.0));
  ASSERT_EQ(est.on_gnss(gnss(0.0, 0.0)), estimation::Outcome::kInitialised);
  for (int k = 1; k <= 100; ++k) {
    est.on_imu(imu(0.01 * k, 0.0, 0.0));
    if (k % 20 == 0) est.on_gnss(gnss(0.01 * k, 0.0));
  }
  const auto before = est.counters();
  ASSERT_EQ(before.outliers_rejected, 0u);
  // A yaw-rate step of 0.8 rad/s: gated out until the IMU limit, then heading and rate restart.
  const int n_imu = est.ekf().params().max_consecutive_imu_rejections;
  for (int k = 1; k <= n_imu; ++k) {
    const double t = 1.0 + 0.01 * k;
    EXPECT_EQ(est.on_imu(imu(t, 0.8 * (t - 1.0), 0.8)),
              k < n_imu ? estimation::Outcome::kOutlier : estimation::Outcome::kReinitialised);
  }
  // A persistent 100 m GNSS jump: gated out until the GNSS limit, then the position restarts.
  const int n_gnss = est.ekf().params().max_consecutive_gnss_rejections;
  for (int k = 1; k <= n_gnss; ++k) {
    EXPECT_EQ(est.on_gnss(gnss(1.05 + 0.01 * k, 100.0)),
              k < n_gnss ? estimation::Outcome::kOutlier : estimation::Outcome::kReinitialised);
  }
  const auto& c = est.counters();
  EXPECT_EQ(c.imu_reinitialisations, 1u);
  EXPECT_EQ(c.gnss_reinitialisations, 1u);
  EXPECT_EQ(c.outliers_rejected, before.outliers_rejected + (n_imu - 1) + (n_gnss - 1));
  EXPECT_EQ(c.imu_accepted, before.imu_accepted);
  EXPECT_EQ(c.gnss_accepted, before.gnss_accepted);
}

TEST(Estimator, StateMessageCarriesCovarianceAndStatus)
{
  estimation::VehicleEstimate s;
  s.stamp_ns = 1'500'000'000;
  s.pose.x = 3.0;
  s.covariance[0] = 2.5;
  s.covariance[48] = 0.1;
  s.status = EstimateStatus::kDegraded;
  const auto m = estimation::to_msg(s);
  EXPECT_EQ(m.header().stamp().sec(), 1);
  EXPECT_EQ(m.header().stamp().nanosec(), 500'000'000u);
  EXPECT_EQ(m.x(), 3.0);
  EXPECT_EQ(m.covariance()[0], 2.5);
  EXPECT_EQ(m.covariance()[48], 0.1);
  EXPECT_EQ(m.status(), curvetrack_msgs::msg::VehicleState_Constants::STATUS_DEGRADED);
}

TEST(Estimator, SensorMessagesBecomeMeasurementsStampedInSeconds)
{
  curvetrack_msgs::msg::Gnss g;
  g.header().stamp().sec(12);
  g.header().stamp().nanosec(250'000'000);
  g.fix(false);
  g.x(10.0);
  g.vy(-2.0);
  g.position_std(1.5);
  const estimation::GnssMeasurement gm = estimator::from_msg(g);
  EXPECT_DOUBLE_EQ(gm.stamp, 12.25);
  EXPECT_FALSE(gm.fix);
  EXPECT_EQ(gm.x, 10.0);
  EXPECT_EQ(gm.vy, -2.0);
  EXPECT_EQ(gm.position_std, 1.5);
  curvetrack_msgs::msg::Imu i;
  i.header().stamp().sec(3);
  i.heading(0.5);
  i.yaw_rate_std(0.01);
  const estimation::ImuMeasurement im = estimator::from_msg(i);
  EXPECT_DOUBLE_EQ(im.stamp, 3.0);
  EXPECT_EQ(im.heading, 0.5);
  EXPECT_EQ(im.yaw_rate_std, 0.01);
  curvetrack_msgs::msg::Airspeed a;
  a.header().stamp().nanosec(20'000'000);
  a.airspeed(19.5);
  const estimation::AirspeedMeasurement am = estimator::from_msg(a);
  EXPECT_DOUBLE_EQ(am.stamp, 0.02);
  EXPECT_EQ(am.airspeed, 19.5);
  EXPECT_DOUBLE_EQ(estimator::stamp_seconds(a.header().stamp()), 0.02);
}

TEST(EstimatorParams, ClockModeNeedsSimTimeAndEkfFieldsAreRead)
{
  config::ParameterSet p(estimator::EstimatorParams::schema());
  const config::Origin o{"estimator.yaml", 4};
  p.set("publish_mode", std::string("clock"), o);
  EXPECT_THROW(estimator::EstimatorParams::from(p), InputError);
  p.set("use_sim_time", true, o);
  p.set("ekf.q_wind", 0.05, o);
  p.set("ekf.gnss_timeout", 2.0, o);
  const auto e = estimator::EstimatorParams::from(p);
  EXPECT_EQ(e.publish_mode, estimator::PublishMode::kClock);
  EXPECT_DOUBLE_EQ(e.ekf.q_wind, 0.05);
  EXPECT_DOUBLE_EQ(e.ekf.gnss_timeout, 2.0);
  EXPECT_THROW(p.set("ekf.q_wind", -1.0, o), InputError);
  EXPECT_EQ(e.ekf.max_consecutive_imu_rejections, estimation::EkfParams{}.max_consecutive_imu_rejections);
  p.set("ekf.max_consecutive_imu_rejections", std::int64_t{8}, o);
  EXPECT_EQ(estimator::EstimatorParams::from(p).ekf.max_consecutive_imu_rejections, 8);
  EXPECT_THROW(p.set("ekf.max_consecutive_imu_rejections", std::int64_t{0}, o), InputError);
}

TEST(EstimatorParams, TheDeployedParamsFileLoads)
{
  config::ParameterSet p(estimator::EstimatorParams::schema());
  config::apply_params_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/estimator.yaml", "/uav1/estimator", p);
  const auto e = estimator::EstimatorParams::from(p);
  EXPECT_EQ(e.publish_mode, estimator::PublishMode::kClock);
  EXPECT_TRUE(e.use_sim_time);
}
