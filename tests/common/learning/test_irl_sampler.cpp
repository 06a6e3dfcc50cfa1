// The one IRL integrator (learning/irl_sampler.hpp): the trapezoid on E with U held over each step,
// intervals back to back or spaced, and the drops (gap, version, episode, abandon).
#include <gtest/gtest.h>

#include <vector>

#include "learning/irl_sampler.hpp"

using namespace curvetrack;
using learning::ClosedInterval;
using learning::IrlSampler;
using learning::IrlSamplerParams;

namespace {

constexpr std::int64_t kMs = 1'000'000;

IrlSamplerParams every_100ms(std::int64_t spacing_ns = 0)
{
  IrlSamplerParams p;
  p.interval_ns = 100 * kMs;
  p.spacing_ns = spacing_ns;
  p.max_step_gap_ns = 50 * kMs;
  return p;
}

// Steps at 20 ms from t0 with E = a + b t and U = u (constant), errors (k, 0, 0).
std::vector<ClosedInterval> run(IrlSampler& s, int steps, double a, double b, double u, std::uint32_t version = 0)
{
  std::vector<ClosedInterval> out;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.02 * k;
    const auto r = s.step(20 * kMs * k, Eigen::Vector3d(k, 0, 0), a + b * t, u, version, 1);
    if (r.closed) out.push_back(*r.closed);
  }
  return out;
}

}  // namespace

TEST(IrlSampler, IntegratesTheTrapezoidOfEAndTheHeldUOverEachInterval)
{
  IrlSampler s(every_100ms());
  // E linear in t: the trapezoid is exact; U = 0.5 held: 0.05 per interval.
  const auto samples = run(s, 21, 2.0, 10.0, 0.5);  // 0 .. 0.4 s: four intervals back to back
  ASSERT_EQ(samples.size(), 4u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t0 = 0.1 * static_cast<double>(i);
    const double t1 = t0 + 0.1;
    const double expected = 2.0 * 0.1 + 5.0 * (t1 * t1 - t0 * t0) + 0.5 * 0.1;
    EXPECT_NEAR(samples[i].sample.rho, expected, 1e-12) << i;
    EXPECT_NEAR(samples[i].sample.interval, 0.1, 1e-12);
    EXPECT_EQ(samples[i].sample.e_start.x(),
              5.0 * static_cast<double>(i));  // back to back: it starts where the last ended
    EXPECT_EQ(samples[i].sample.e_end.x(), 5.0 * static_cast<double>(i + 1));
    EXPECT_EQ(samples[i].episode, 1u);
  }
}

TEST(IrlSampler, SpacingOpensTheNextIntervalAfterTheSpacingFromTheLastStart)
{
  IrlSampler s(every_100ms(300 * kMs));
  const auto samples = run(s, 50, 1.0, 0.0, 0.0);  // 0 .. 0.98 s: starts at 0, 0.3, 0.6, 0.9 (open at the end)
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].sample.e_start.x(), 0.0);
  EXPECT_EQ(samples[1].sample.e_start.x(), 15.0);
  EXPECT_EQ(samples[2].sample.e_start.x(), 30.0);
  EXPECT_TRUE(s.interval_open());
}

TEST(IrlSampler, AGapAVersionOrAnEpisodeChangeDropsTheOpenIntervalAndOpensTheNext)
{
  IrlSampler s(every_100ms());
  const Eigen::Vector3d e = Eigen::Vector3d::Zero();
  EXPECT_FALSE(s.step(0, e, 1, 0, 0, 1).dropped);
  EXPECT_FALSE(s.step(20 * kMs, e, 1, 0, 0, 1).dropped);
  EXPECT_TRUE(s.step(90 * kMs, e, 1, 0, 0, 1).dropped);   // 70 ms gap > 50 ms
  EXPECT_TRUE(s.interval_open());                         // the next one opened at 90 ms
  EXPECT_TRUE(s.step(110 * kMs, e, 1, 0, 7, 1).dropped);  // another version
  EXPECT_TRUE(s.step(130 * kMs, e, 1, 0, 7, 2).dropped);  // another episode
  EXPECT_TRUE(s.step(130 * kMs, e, 1, 0, 7, 2).dropped);  // time did not advance
  // From 130 ms (the last start), no drop: the sample closes at 230 ms with version 7, episode 2.
  std::optional<ClosedInterval> closed;
  for (std::int64_t t = 150; t <= 230; t += 20) {
    const auto r = s.step(t * kMs, e, 1, 0, 7, 2);
    EXPECT_FALSE(r.dropped);
    if (r.closed) closed = r.closed;
  }
  ASSERT_TRUE(closed.has_value());
  EXPECT_EQ(closed->sample.policy_version, 7u);
  EXPECT_EQ(closed->episode, 2u);
  EXPECT_NEAR(closed->sample.rho, 0.1, 1e-12);
}

TEST(IrlSampler, AbandonDropsAndEitherKeepsOrRestartsTheSchedule)
{
  const Eigen::Vector3d e = Eigen::Vector3d::Zero();
  IrlSampler keep(every_100ms(300 * kMs));
  keep.step(0, e, 1, 0, 0, 1);
  EXPECT_TRUE(keep.abandon(false));
  EXPECT_FALSE(keep.abandon(false));  // nothing open any more
  keep.step(20 * kMs, e, 1, 0, 0, 1);
  EXPECT_TRUE(keep.interval_open());  // never closed: no schedule yet, so it opens at once

  IrlSampler spaced(every_100ms(300 * kMs));
  for (std::int64_t t = 0; t <= 100; t += 20) spaced.step(t * kMs, e, 1, 0, 0, 1);  // closed at 100 ms
  spaced.step(120 * kMs, e, 1, 0, 0, 1);
  EXPECT_FALSE(spaced.interval_open());  // waits for 300 ms
  spaced.abandon(true);
  spaced.step(140 * kMs, e, 1, 0, 0, 1);
  EXPECT_TRUE(spaced.interval_open());  // the schedule restarted
}

TEST(IrlSampler, RefusesInvalidParameters)
{
  IrlSamplerParams p = every_100ms();
  p.interval_ns = 0;
  EXPECT_THROW(IrlSampler{p}, std::invalid_argument);
  p = every_100ms(-1);
  EXPECT_THROW(IrlSampler{p}, std::invalid_argument);
  p = every_100ms();
  p.max_step_gap_ns = 0;
  EXPECT_THROW(IrlSampler{p}, std::invalid_argument);
}
