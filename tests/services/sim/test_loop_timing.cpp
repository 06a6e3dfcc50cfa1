#include "sim/loop_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace curvetrack::sim {
namespace {

constexpr std::int64_t kMs = 1000000;

TEST(LoopTiming, LatencyIsTheFirstAnswersArrivalLessTheStepsPublication)
{
  LoopTiming t(2);
  for (int k = 0; k < 100; ++k) {
    const std::int64_t stamp = static_cast<std::int64_t>(k) * 20 * kMs, wall = 1000 * kMs + stamp;
    t.step_published(stamp, wall);
    t.command_arrived(0, stamp, wall + (k < 97 ? 1 : 9) * kMs);  // three slow answers of 100
    t.command_arrived(0, stamp, wall + 15 * kMs);                // a second answer: not counted
    t.command_arrived(1, stamp, wall + 2 * kMs);
  }
  EXPECT_EQ(t.samples(), 200U);
  EXPECT_NEAR(t.percentile_ms(50), 2.0, 0.011);
  EXPECT_NEAR(t.percentile_ms(99), 9.0, 0.011);
  EXPECT_NEAR(t.max_ms(), 9.0, 1e-9);
}

TEST(LoopTiming, AnswersToUnknownOrOlderStepsAreNotCounted)
{
  LoopTiming t(1);
  EXPECT_TRUE(std::isnan(t.percentile_ms(50)));
  t.step_published(40 * kMs, 100 * kMs);
  t.command_arrived(0, 20 * kMs, 101 * kMs);  // a step never published (or long forgotten)
  t.command_arrived(0, 40 * kMs, 103 * kMs);
  t.command_arrived(0, 40 * kMs, 104 * kMs);
  t.command_arrived(5, 40 * kMs, 104 * kMs);  // no such vehicle
  EXPECT_EQ(t.samples(), 1U);
  EXPECT_NEAR(t.max_ms(), 3.0, 1e-9);
  for (std::size_t k = 0; k < LoopTiming::kRememberedSteps; ++k) t.step_published((41 + k) * kMs, 200 * kMs);
  t.step_published(20 * kMs, 300 * kMs);  // an older stamp again (a reset never rewinds time; still ignored)
  t.command_arrived(0, 20 * kMs, 301 * kMs);
  EXPECT_EQ(t.samples(), 1U);
}

TEST(LoopTiming, MissedPeriodsAreCountedPerVehicle)
{
  LoopTiming t(3);
  t.step_flown(0, true);
  t.step_flown(1, false);
  t.step_flown(1, false);
  t.step_flown(2, false);
  t.step_flown(7, false);  // no such vehicle
  EXPECT_EQ(t.missed(0), 0U);
  EXPECT_EQ(t.missed(1), 2U);
  EXPECT_EQ(t.missed(), 3U);
}

TEST(LoopTiming, LatenciesBeyondTheLastBinReportTheLargestSeen)
{
  LoopTiming t(1);
  t.step_published(0, 0);
  t.command_arrived(0, 0, 750 * kMs);
  EXPECT_NEAR(t.percentile_ms(50), 750.0, 1e-9);
  EXPECT_NEAR(t.max_ms(), 750.0, 1e-9);
}

}  // namespace
}  // namespace curvetrack::sim
