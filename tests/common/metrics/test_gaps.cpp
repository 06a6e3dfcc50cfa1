// find_gaps: a link cut in a 50 Hz stream is one gap of its length; jitter, a lost sample under a
// lenient rule and a slow topic's own period are none; missing samples are counted at the median.
#include <gtest/gtest.h>

#include <vector>

#include "metrics/gaps.hpp"

using curvetrack::metrics::find_gaps;
using curvetrack::metrics::GapRule;
using curvetrack::metrics::kRecordingGapRule;

TEST(Gaps, ACutIsOneGapOfItsLengthWithTheSamplesItHeld)
{
  std::vector<double> t;
  for (int k = 0; k < 1500; ++k)  // 50 Hz for 30 s, nothing from 10 s to 20 s
    if (k < 500 || k >= 1000) t.push_back(0.02 * k);
  const auto g = find_gaps(t, kRecordingGapRule);
  EXPECT_EQ(g.samples, 1000u);
  EXPECT_NEAR(g.step, 0.02, 1e-9);
  EXPECT_EQ(g.gaps, 1u);
  EXPECT_NEAR(g.longest, 10.02, 1e-9);
  EXPECT_NEAR(g.gap_time, 10.02, 1e-9);
  EXPECT_NEAR(g.longest_start, 9.98, 1e-9);
  EXPECT_EQ(g.missing, 500u);
}

TEST(Gaps, JitterALatchedTopicAndASlowPeriodAreNoGapsAndOrderDoesNotMatter)
{
  std::vector<double> t;
  for (int k = 999; k >= 0; --k)  // 50 Hz with 5 ms jitter, in reverse order, one stamp twice
    t.push_back(0.02 * k + (k % 2 ? 0.005 : 0.0));
  t.push_back(t.back());
  const auto g = find_gaps(t);
  EXPECT_EQ(g.gaps, 0u);
  EXPECT_EQ(g.samples, 1001u);
  EXPECT_EQ(find_gaps({3.0}).gaps, 0u);
  EXPECT_EQ(find_gaps({3.0}).step, 0.0);
  std::vector<double> slow;
  slow.reserve(12);
  for (int k = 0; k < 12; ++k) slow.push_back(5.0 * k);
  EXPECT_EQ(find_gaps(slow).gaps, 0u);
  EXPECT_NEAR(find_gaps(slow).step, 5.0, 1e-9);
}

TEST(Gaps, TheRuleSetsWhatCounts)
{
  const std::vector<double> one_lost{0.0, 0.02, 0.04, 0.08, 0.10, 0.12};  // a 40 ms interval
  const auto strict = find_gaps(one_lost);                                // 1.5 x the median
  EXPECT_EQ(strict.gaps, 1u);
  EXPECT_EQ(strict.missing, 1u);
  EXPECT_TRUE(curvetrack::metrics::is_gap(strict, 0.04));
  EXPECT_EQ(find_gaps(one_lost, kRecordingGapRule).gaps, 0u);
  EXPECT_EQ(find_gaps(one_lost, GapRule{1.5, 0.05}).gaps, 0u);  // not above the floor
}
