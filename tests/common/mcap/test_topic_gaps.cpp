// GapFinder: a link cut in a 50 Hz stream is one gap of its length; jitter and a slow topic's own
// period are none.
#include <gtest/gtest.h>

#include <cstdint>

#include "mcap/topic_gaps.hpp"

using curvetrack::mcap::GapFinder;

namespace {
constexpr std::uint64_t kMs = 1'000'000;
}

TEST(TopicGaps, ACutIsOneGapOfItsLengthOnEveryChannelItHit)
{
  GapFinder f;
  // /a at 50 Hz for 30 s with nothing from 10 s to 20 s; /b at 1 Hz with the same cut.
  for (std::uint64_t t = 0; t < 30'000; t += 20)
    if (t < 10'000 || t >= 20'000) f.add("/a", t * kMs);
  for (std::uint64_t t = 0; t < 30'000; t += 1'000)
    if (t < 10'000 || t >= 20'000) f.add("/b", t * kMs);
  const auto r = f.result();
  EXPECT_EQ(r.at("/a").messages, 1000u);
  EXPECT_NEAR(r.at("/a").median_interval, 0.02, 1e-9);
  EXPECT_EQ(r.at("/a").gaps, 1u);
  EXPECT_NEAR(r.at("/a").longest, 10.02, 1e-9);
  EXPECT_NEAR(r.at("/a").gap_time, 10.02, 1e-9);
  EXPECT_EQ(r.at("/a").longest_start, 9'980 * kMs);
  EXPECT_EQ(r.at("/b").gaps, 1u);
  EXPECT_NEAR(r.at("/b").longest, 11.0, 1e-9);
}

TEST(TopicGaps, JitterLossOfSingleSamplesAndASlowPeriodAreNoGaps)
{
  GapFinder f;
  // 50 Hz with +-5 ms jitter and every 10th sample lost (a 40 ms interval), in arrival order
  // reversed: the finder sorts.
  for (int k = 999; k >= 0; --k)
    if (k % 10 != 5) f.add("/c", static_cast<std::uint64_t>(k) * 20 * kMs + (k % 2 ? 5 : 0) * kMs);
  f.add("/latched", 0);  // a latched topic: one message
  for (std::uint64_t t = 0; t < 60; t += 5) f.add("/slow", t * 1000 * kMs);  // every 5 s, its own period
  const auto r = f.result();
  EXPECT_EQ(r.at("/c").gaps, 0u);
  EXPECT_GT(r.at("/c").longest, 0.03);
  EXPECT_EQ(r.at("/latched").messages, 1u);
  EXPECT_EQ(r.at("/latched").gaps, 0u);
  EXPECT_EQ(r.at("/slow").gaps, 0u);
  EXPECT_NEAR(r.at("/slow").median_interval, 5.0, 1e-9);
}

TEST(TopicGaps, TheRuleSetsWhatCounts)
{
  GapFinder strict({2.0, 0.01});
  for (std::uint64_t t : {0, 20, 40, 100, 120, 140}) strict.add("/a", t * kMs);  // one 60 ms interval
  EXPECT_EQ(strict.result().at("/a").gaps, 1u);
  GapFinder lenient;  // factor 5, at least 0.25 s
  for (std::uint64_t t : {0, 20, 40, 100, 120, 140}) lenient.add("/a", t * kMs);
  EXPECT_EQ(lenient.result().at("/a").gaps, 0u);
}
