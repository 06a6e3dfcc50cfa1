// Safeguarded policy improvement (learning/safeguarded_improvement.hpp): scoring a batch, accepting
// only a verified improvement, shrinking the step on refusal, finishing, and resuming from a state.
#include <gtest/gtest.h>

#include "learning/safeguarded_improvement.hpp"

namespace curvetrack::learning {
namespace {

IrlSample sample(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double rho, double interval = 0.5)
{
  IrlSample s;
  s.e_start = start;
  s.e_end = end;
  s.rho = rho;
  s.interval = interval;
  return s;
}

BatchScore score(double cost, double tracking_rate, std::size_t tracking_samples = 10)
{
  BatchScore s;
  s.samples = 100;
  s.cost = cost;
  s.tracking_samples = tracking_samples;
  s.tracking_rate = tracking_rate;
  return s;
}

Eigen::VectorXd vec(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }

TEST(ScoreBatch, MeanCostOverAllAndCostRateInsideTheTrackingRegion)
{
  const TrackingRegion region;  // 10 m, 5 m, 0.3 rad
  const std::vector<IrlSample> batch = {
      sample({1, 1, 0.1}, {0.5, 0.5, 0.05}, 2.0),  // inside: rate 4 /s
      sample({2, -1, 0}, {1, -0.5, 0}, 1.0),       // inside: rate 2 /s
      sample({50, 1, 0.1}, {1, 1, 0.1}, 30.0),     // starts outside
      sample({1, 1, 0.1}, {1, 6, 0.1}, 9.0),       // ends outside
  };
  const BatchScore s = score_batch(batch, region);
  EXPECT_EQ(s.samples, 4u);
  EXPECT_DOUBLE_EQ(s.cost, (2.0 + 1.0 + 30.0 + 9.0) / 4.0);
  EXPECT_EQ(s.tracking_samples, 2u);
  EXPECT_DOUBLE_EQ(s.tracking_rate, 3.0);
  EXPECT_EQ(score_batch({}, region).samples, 0u);
}

TEST(SafeguardedImprovement, FirstBatchIsTheIncumbentAndTheCandidateStepsTowardsItsFit)
{
  SafeguardParams p;
  p.initial_step = 0.5;
  SafeguardedImprovement guard(p);
  const auto d = guard.offer(vec(0, 0), score(10, 2), vec(4, 2));
  EXPECT_EQ(d.verdict, SafeguardVerdict::kFirst);
  EXPECT_DOUBLE_EQ(d.step, 0.5);
  EXPECT_TRUE(d.next.isApprox(vec(2, 1)));
  EXPECT_TRUE(guard.incumbent().isApprox(vec(0, 0)));
}

TEST(SafeguardedImprovement, AcceptsOnlyLowerCostThatTracksNoWorse)
{
  SafeguardedImprovement guard(SafeguardParams{});
  guard.offer(vec(0, 0), score(10, 2), vec(4, 2));
  // Cheaper but tracking worse: refused, half a step from the incumbent's fit.
  auto d = guard.offer(vec(4, 2), score(8, 2.5), vec(9, 9));
  EXPECT_EQ(d.verdict, SafeguardVerdict::kRefused);
  EXPECT_NE(d.reason.find("tracking cost rate"), std::string::npos) << d.reason;
  EXPECT_TRUE(d.next.isApprox(vec(2, 1)));
  EXPECT_TRUE(guard.incumbent().isApprox(vec(0, 0)));
  // Costlier: refused, a quarter step.
  d = guard.offer(vec(2, 1), score(11, 1), vec(9, 9));
  EXPECT_EQ(d.verdict, SafeguardVerdict::kRefused);
  EXPECT_NE(d.reason.find("mean cost per sample"), std::string::npos) << d.reason;
  EXPECT_TRUE(d.next.isApprox(vec(1, 0.5)));
  // Better on both: accepted, it becomes the incumbent and the step grows (0.25 * 1.5).
  d = guard.offer(vec(1, 0.5), score(9, 1.9), vec(3, 4.5));
  EXPECT_EQ(d.verdict, SafeguardVerdict::kAccepted);
  EXPECT_TRUE(guard.incumbent().isApprox(vec(1, 0.5)));
  EXPECT_DOUBLE_EQ(d.step, 0.375);
  EXPECT_TRUE(d.next.isApprox(vec(1 + 0.375 * 2, 0.5 + 0.375 * 4)));
  EXPECT_EQ(guard.accepted(), 1);
  EXPECT_EQ(guard.refused(), 2);
}

TEST(SafeguardedImprovement, ACandidateWithoutTrackingSamplesIsRefused)
{
  SafeguardedImprovement guard(SafeguardParams{});
  guard.offer(vec(0, 0), score(10, 2), vec(1, 1));
  const auto d = guard.offer(vec(1, 1), score(1, 0, 0), vec(2, 2));
  EXPECT_EQ(d.verdict, SafeguardVerdict::kRefused);
}

TEST(SafeguardedImprovement, TheToleranceLetsTrackingBeSlightlyWorse)
{
  SafeguardParams p;
  p.tracking_tolerance = 0.1;
  SafeguardedImprovement guard(p);
  guard.offer(vec(0, 0), score(10, 2), vec(1, 1));
  EXPECT_EQ(guard.offer(vec(1, 1), score(9, 2.15), vec(2, 2)).verdict, SafeguardVerdict::kAccepted);
}

TEST(SafeguardedImprovement, FinishesWithTheIncumbentOnceTheStepIsTooSmall)
{
  SafeguardParams p;
  p.min_step = 0.2;
  SafeguardedImprovement guard(p);
  guard.offer(vec(0, 0), score(10, 2), vec(8, 8));
  EXPECT_EQ(guard.offer(vec(8, 8), score(20, 2), vec(0, 0)).verdict, SafeguardVerdict::kRefused);  // 0.5
  EXPECT_EQ(guard.offer(vec(4, 4), score(20, 2), vec(0, 0)).verdict, SafeguardVerdict::kRefused);  // 0.25
  const auto d = guard.offer(vec(2, 2), score(20, 2), vec(0, 0));                                  // 0.125
  EXPECT_EQ(d.verdict, SafeguardVerdict::kFinished);
  EXPECT_DOUBLE_EQ(d.step, 0.0);
  EXPECT_TRUE(d.next.isApprox(vec(0, 0)));
}

TEST(SafeguardedImprovement, ResumesExactlyFromItsState)
{
  SafeguardedImprovement guard(SafeguardParams{});
  EXPECT_FALSE(guard.state().has_value());
  guard.offer(vec(0, 0), score(10, 2), vec(4, 2));
  guard.offer(vec(4, 2), score(12, 2), vec(9, 9));  // refused: step 0.5
  SafeguardedImprovement resumed(SafeguardParams{});
  resumed.restore(*guard.state());
  const auto a = guard.offer(vec(2, 1), score(9, 1), vec(6, 6));
  const auto b = resumed.offer(vec(2, 1), score(9, 1), vec(6, 6));
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_TRUE(a.next.isApprox(b.next));
  EXPECT_EQ(resumed.refused(), 1);
  EXPECT_EQ(resumed.accepted(), 1);
}

TEST(SafeguardedImprovement, RefusesBadParametersAndMismatchedVectors)
{
  SafeguardParams p;
  p.shrink = 1.0;
  EXPECT_THROW(SafeguardedImprovement{p}, std::invalid_argument);
  p = SafeguardParams{};
  p.min_step = 2.0;
  EXPECT_THROW(SafeguardedImprovement{p}, std::invalid_argument);
  SafeguardedImprovement guard(SafeguardParams{});
  EXPECT_THROW(guard.offer(vec(0, 0), score(1, 1), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::learning
