#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "estimation/tracking_ekf.hpp"

using namespace curvetrack::estimation;

namespace {

// Straight flight east at 20 m/s, no wind: exact measurements at the given stamp.
GnssMeasurement gnss_at(double t, double dx = 0.0)
{
  return {t, true, 20.0 * t + dx, 0.0, 20.0, 0.0, 0.5, 0.1};
}
ImuMeasurement imu_at(double t) { return {t, 0.0, 0.0, 0.01, 0.005}; }
AirspeedMeasurement airspeed_at(double t) { return {t, 20.0, 0.3}; }

// Feed 0..t_end: IMU at 100 Hz, airspeed at 20 Hz, GNSS at 5 Hz, all in stamp order.
void feed_in_order(TrackingEkf& ekf, double t_end)
{
  for (int i = 0; i * 0.01 <= t_end + 1e-9; ++i) {
    const double t = i * 0.01;
    if (i % 20 == 0) ekf.process(gnss_at(t));
    ekf.process(imu_at(t));
    if (i % 5 == 0) ekf.process(airspeed_at(t));
  }
}

}  // namespace

TEST(TrackingEkf, InitialisesFromTheFirstFix)
{
  TrackingEkf ekf;
  EXPECT_FALSE(ekf.estimate_at(0.0));
  EXPECT_EQ(ekf.status_at(0.0), EstimateStatus::kInitializing);
  EXPECT_EQ(ekf.process(imu_at(0.0)), Outcome::kBeforeInit);
  EXPECT_EQ(ekf.process(airspeed_at(0.0)), Outcome::kBeforeInit);
  EXPECT_EQ(ekf.process(gnss_at(0.0)), Outcome::kInitialised);
  const auto e = ekf.estimate_at(0.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->status, EstimateStatus::kOk);
  EXPECT_NEAR(e->x(kV), 20.0, 1e-12);
  EXPECT_NEAR(e->x(kPsi), 0.0, 1e-12);
  // Prediction: one second later it is 20 m further east.
  EXPECT_NEAR(ekf.estimate_at(1.0)->x(kX), 20.0, 1e-9);
}

TEST(TrackingEkf, OutOfOrderMeasurementGivesTheInOrderResult)
{
  TrackingEkf in_order, shuffled;
  feed_in_order(in_order, 2.0);
  // Same data, but every GNSS fix arrives 0.1 s late (after ten IMU samples).
  std::vector<GnssMeasurement> pending;
  for (int i = 0; i * 0.01 <= 2.0 + 1e-9; ++i) {
    const double t = i * 0.01;
    if (i % 20 == 0) pending.push_back(gnss_at(t));
    if (t == 0.0) {  // the first fix initialises and has to come first
      shuffled.process(pending.back());
      pending.clear();
    }
    shuffled.process(imu_at(t));
    if (i % 5 == 0) shuffled.process(airspeed_at(t));
    if (!pending.empty() && t >= pending.front().stamp + 0.1 - 1e-9) {
      EXPECT_EQ(shuffled.process(pending.front()), Outcome::kFusedLate);
      pending.erase(pending.begin());
    }
  }
  for (const auto& g : pending) shuffled.process(g);
  EXPECT_GT(shuffled.counters().late_reprocessed, 5u);
  const auto a = in_order.estimate_at(2.0), b = shuffled.estimate_at(2.0);
  ASSERT_TRUE(a && b);
  EXPECT_LT((a->x - b->x).norm(), 1e-9);
  EXPECT_LT((a->P - b->P).norm(), 1e-9);
}

TEST(TrackingEkf, TooOldMeasurementIsRejectedAndCounted)
{
  EkfParams p;
  p.history_horizon = 0.5;
  TrackingEkf ekf(p);
  feed_in_order(ekf, 3.0);
  const auto before = ekf.estimate_at(3.0);
  EXPECT_EQ(ekf.process(gnss_at(2.0, 30.0)), Outcome::kTooOld);
  EXPECT_EQ(ekf.counters().too_old_rejected, 1u);
  EXPECT_LT((ekf.estimate_at(3.0)->x - before->x).norm(), 1e-12);
}

TEST(TrackingEkf, OutlierIsGatedAndCounted)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 3.0);
  const double x_before = ekf.estimate_at(3.01)->x(kX);
  EXPECT_EQ(ekf.process(gnss_at(3.01, 50.0)), Outcome::kOutlier);  // a 50 m jump
  EXPECT_EQ(ekf.counters().outliers_rejected, 1u);
  EXPECT_NEAR(ekf.estimate_at(3.01)->x(kX), x_before, 0.05);
  // A heading 1 rad off is gated too.
  EXPECT_EQ(ekf.process(ImuMeasurement{3.02, 1.0, 0.0, 0.01, 0.005}), Outcome::kOutlier);
  EXPECT_EQ(ekf.counters().outliers_rejected, 2u);
  EXPECT_NEAR(ekf.estimate_at(3.02)->x(kPsi), 0.0, 0.01);
}

TEST(TrackingEkf, PersistentJumpReinitialisesPosition)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 1.0);
  for (int k = 1; k <= ekf.params().max_consecutive_gnss_rejections; ++k) ekf.process(gnss_at(1.0 + 0.2 * k, 100.0));
  EXPECT_EQ(ekf.counters().gnss_reinitialisations, 1u);
  const double t = 1.0 + 0.2 * ekf.params().max_consecutive_gnss_rejections;
  EXPECT_NEAR(ekf.estimate_at(t)->x(kX), 20.0 * t + 100.0, 1.0);
}

// IMU samples of a turn at `rate` entered instantly at t0 (heading ramp consistent with it).
ImuMeasurement turning_imu(double t0, double rate, int k)
{
  const double t = t0 + 0.01 * k;
  return ImuMeasurement{t, rate * (t - t0), rate, 0.01, 0.005};
}

// The filter converged at yaw rate 0, then the aircraft snaps into a 0.8 rad/s turn (a
// bang-bang policy does this). With the yaw-rate noise of the observed lock-out (0.2) the
// random-walk model cannot follow a step that size: the rate, then the heading get gated out,
// and without a recovery the filter would not fuse the IMU again.
TEST(TrackingEkf, YawRateStepTheModelCannotFollowReinitialisesHeadingAndRate)
{
  EkfParams p;
  p.q_yaw_rate = 0.2;
  TrackingEkf ekf(p);
  feed_in_order(ekf, 1.0);
  ASSERT_EQ(ekf.counters().outliers_rejected, 0u);
  const double rate = 0.8, t0 = 1.0;
  auto turning = [&](int k) { return turning_imu(t0, rate, k); };
  const int n = ekf.params().max_consecutive_imu_rejections;
  for (int k = 1; k < n; ++k) EXPECT_EQ(ekf.process(turning(k)), Outcome::kOutlier) << "sample " << k;
  EXPECT_EQ(ekf.process(turning(n)), Outcome::kReinitialised);
  EXPECT_EQ(ekf.counters().imu_reinitialisations, 1u);
  EXPECT_EQ(ekf.counters().outliers_rejected, static_cast<std::uint64_t>(n - 1));
  EXPECT_EQ(ekf.counters().gnss_reinitialisations, 0u);
  const auto reset = ekf.estimate_at(turning(n).stamp);
  EXPECT_NEAR(reset->x(kPsiRate), rate, 1e-9);
  EXPECT_NEAR(reset->x(kPsi), turning(n).heading, 1e-9);
  EXPECT_NEAR(reset->P(kPsiRate, kPsiRate), 0.005 * 0.005, 1e-12);
  EXPECT_EQ(reset->P(kPsi, kX), 0.0) << "restarted uncorrelated";
  // From then on every sample of the turn fuses and the filter follows it.
  const std::uint64_t accepted = ekf.counters().imu_accepted;
  for (int k = n + 1; k <= 100; ++k) EXPECT_EQ(ekf.process(turning(k)), Outcome::kFused) << "sample " << k;
  EXPECT_EQ(ekf.counters().imu_accepted, accepted + 100 - n);
  EXPECT_EQ(ekf.counters().imu_reinitialisations, 1u);
  const auto e = ekf.estimate_at(turning(100).stamp);
  EXPECT_NEAR(e->x(kPsiRate), rate, 0.02);
  EXPECT_NEAR(e->x(kPsi), turning(100).heading, 0.02);
}

// The default yaw-rate noise is sized for the aircraft's yaw accelerations: the same step is
// followed by the filter itself, without a reset.
TEST(TrackingEkf, DefaultYawRateNoiseFollowsTheStepWithoutReinitialising)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 1.0);
  for (int k = 1; k <= 5; ++k) ekf.process(turning_imu(1.0, 0.8, k));
  for (int k = 6; k <= 20; ++k) EXPECT_EQ(ekf.process(turning_imu(1.0, 0.8, k)), Outcome::kFused) << "sample " << k;
  EXPECT_EQ(ekf.counters().imu_reinitialisations, 0u);
  EXPECT_LE(ekf.counters().outliers_rejected, 4u);
  const auto e = ekf.estimate_at(1.2);
  EXPECT_NEAR(e->x(kPsiRate), 0.8, 0.02);
  EXPECT_NEAR(e->x(kPsi), 0.8 * 0.2, 0.02);
}

// A wild IMU sample, or a burst one shorter than the limit, is gated out and changes nothing.
TEST(TrackingEkf, ShortImuOutlierBurstIsRejectedWithoutReinitialising)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 1.0);
  const auto before = ekf.estimate_at(1.0);
  EXPECT_EQ(ekf.process(ImuMeasurement{1.01, 1.0, 2.0, 0.01, 0.005}), Outcome::kOutlier);  // single
  EXPECT_EQ(ekf.process(imu_at(1.02)), Outcome::kFused);
  const int n = ekf.params().max_consecutive_imu_rejections;
  for (int k = 1; k < n; ++k)
    EXPECT_EQ(ekf.process(ImuMeasurement{1.02 + 0.01 * k, -1.0, 2.0, 0.01, 0.005}), Outcome::kOutlier) << k;
  const double t = 1.02 + 0.01 * n;
  EXPECT_EQ(ekf.process(imu_at(t)), Outcome::kFused) << "the run of rejections was reset by an accepted sample";
  EXPECT_EQ(ekf.counters().imu_reinitialisations, 0u);
  EXPECT_EQ(ekf.counters().outliers_rejected, static_cast<std::uint64_t>(n));
  const auto after = ekf.estimate_at(t);
  EXPECT_NEAR(after->x(kPsi), 0.0, 0.005);
  EXPECT_NEAR(after->x(kPsiRate), 0.0, 0.01);
  EXPECT_LT(after->P(kPsi, kPsi), 2.0 * before->P(kPsi, kPsi) + 1e-4);
}

// Only consecutive rejections count: one channel failing on alternate samples never restarts.
TEST(TrackingEkf, AlternatingImuOutliersDoNotReinitialise)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 1.0);
  for (int k = 1; k <= 40; ++k) {
    const double t = 1.0 + 0.01 * k;
    const Outcome o = ekf.process(k % 2 ? ImuMeasurement{t, 0.0, 3.0, 0.01, 0.005} : imu_at(t));
    EXPECT_EQ(o, k % 2 ? Outcome::kOutlier : Outcome::kFused) << k;
  }
  EXPECT_EQ(ekf.counters().imu_reinitialisations, 0u);
}

TEST(TrackingEkf, InvalidAndNoFixMeasurementsAreCounted)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 1.0);
  EXPECT_EQ(ekf.process(GnssMeasurement{NAN, true, 0, 0, 0, 0, 1, 1}), Outcome::kInvalid);
  EXPECT_EQ(ekf.process(ImuMeasurement{1.0, NAN, 0, 0.01, 0.01}), Outcome::kInvalid);
  EXPECT_EQ(ekf.process(AirspeedMeasurement{1.0, -3.0, 0.3}), Outcome::kInvalid);
  EXPECT_EQ(ekf.counters().invalid_rejected, 3u);
  GnssMeasurement nofix = gnss_at(1.1);
  nofix.fix = false;
  EXPECT_EQ(ekf.process(nofix), Outcome::kNoFix);
  EXPECT_EQ(ekf.counters().gnss_no_fix, 1u);
  EXPECT_TRUE(ekf.estimate_at(1.1)->x.allFinite());
}

TEST(TrackingEkf, EstimateAtAPastTimeUsesTheHistory)
{
  TrackingEkf ekf;
  feed_in_order(ekf, 2.0);
  const auto past = ekf.estimate_at(1.55);
  ASSERT_TRUE(past);
  EXPECT_NEAR(past->x(kX), 31.0, 0.2);
  EXPECT_FALSE(ekf.estimate_at(0.2));  // older than the 1 s history
  EXPECT_EQ(past->covariance_row_major()[kStateSize * kY + kY], past->P(kY, kY));
}

TEST(TrackingEkf, DropoutGrowsCovarianceAndDegrades)
{
  EkfParams p;
  p.gnss_timeout = 1.0;
  TrackingEkf ekf(p);
  feed_in_order(ekf, 5.0);
  const double var_before = ekf.estimate_at(5.0)->P(kX, kX);
  EXPECT_EQ(ekf.estimate_at(5.0)->status, EstimateStatus::kOk);
  for (int i = 501; i <= 1000; ++i) {  // 5 s of IMU and airspeed only
    ekf.process(imu_at(i * 0.01));
    if (i % 5 == 0) ekf.process(airspeed_at(i * 0.01));
    if (i == 590) {  // 0.9 s into the dropout, inside the timeout (asked then: 5.9 s leaves the history by 10 s)
      const auto early = ekf.estimate_at(5.9);
      ASSERT_TRUE(early.has_value());
      EXPECT_EQ(early->status, EstimateStatus::kOk);
    }
  }
  EXPECT_FALSE(ekf.estimate_at(5.9).has_value());  // older than the history now
  const auto during = ekf.estimate_at(10.0);
  ASSERT_TRUE(during.has_value());
  EXPECT_EQ(during->status, EstimateStatus::kDegraded);
  EXPECT_GT(during->P(kX, kX), 5.0 * var_before);
  EXPECT_NEAR(during->x(kX), 200.0, 3.0 * std::sqrt(during->P(kX, kX)));
  // A fix ends the dropout.
  EXPECT_EQ(ekf.process(gnss_at(10.01)), Outcome::kFused);
  EXPECT_EQ(ekf.estimate_at(10.01)->status, EstimateStatus::kOk);
}

TEST(TrackingEkf, BadParametersThrow)
{
  EkfParams p;
  p.gate_probability = 1.0;
  EXPECT_THROW(TrackingEkf{p}, std::invalid_argument);
  p = EkfParams{};
  p.q_airspeed = -1;
  EXPECT_THROW(TrackingEkf{p}, std::invalid_argument);
  p = EkfParams{};
  p.max_predict_step = NAN;
  EXPECT_THROW(TrackingEkf{p}, std::invalid_argument);
  p = EkfParams{};
  p.max_consecutive_imu_rejections = 0;
  EXPECT_THROW(TrackingEkf{p}, std::invalid_argument);
  p.max_consecutive_imu_rejections = 1;
  EXPECT_NO_THROW(TrackingEkf{p});
}

TEST(TrackingEkf, UnboundedCovarianceIsReportedFailed)
{
  EkfParams p;
  p.failed_position_std = 50.0;
  TrackingEkf ekf(p);
  feed_in_order(ekf, 1.0);
  EXPECT_EQ(ekf.estimate_at(1.0)->status, EstimateStatus::kOk);
  EXPECT_EQ(ekf.estimate_at(2.2)->status, EstimateStatus::kDegraded);
  EXPECT_EQ(ekf.estimate_at(30.0)->status, EstimateStatus::kFailed);  // predicted far without any sensor
}
