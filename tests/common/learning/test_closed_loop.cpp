#include <gtest/gtest.h>

#include <cmath>

#include "control/controller_factory.hpp"
#include "learning/closed_loop.hpp"
#include "learning/policy_iteration.hpp"
#include "learning/tracking_evaluation.hpp"

namespace curvetrack::learning {
namespace {

path::Path straight() { return path::Path({{0, 0}, {1000, 0}, {2000, 0}, {3000, 0}, {4000, 0}}, false); }

control::CriticPolicy lqr_policy()
{
  control::CriticPolicy p;
  p.basis = control::make_basis("trig9", {50.0});
  p.weights = lqr_initial_weights(*p.basis, 19.0, p.cost);
  return p;
}

TEST(EpisodeRunner, RecordsOneRowPerStepAndSamplesWhoseRhoIsTheCost)
{
  const EpisodeRunner runner(straight());
  control::IrlController c(lqr_policy());
  EpisodeSettings s;
  s.duration = 10.0;
  s.e0 = {10.0, -20.0, 0.5};
  s.s0 = 100.0;
  s.record = true;
  s.sample_interval = 0.1;
  s.policy_version = 4;
  const EpisodeResult r = runner.run(c, s);
  ASSERT_EQ(r.rows.size(), 500u);
  EXPECT_NEAR(r.rows[0].x_e, 10.0, 1e-9);
  EXPECT_NEAR(r.rows[0].y_e, -20.0, 1e-9);
  EXPECT_NEAR(r.rows[1].t, 0.02, 1e-12);
  EXPECT_NEAR(r.rows[10].s, 100.0 + 19.0 * 0.2, 1e-9);
  ASSERT_EQ(r.samples.size(), 100u);  // back to back
  double rho_sum = 0.0;
  for (const IrlSample& smp : r.samples) {
    EXPECT_EQ(smp.policy_version, 4u);
    rho_sum += smp.rho;
  }
  EXPECT_NEAR(rho_sum, r.cost, 1e-6 * r.cost);
  // Consecutive samples chain: the end of one is the start of the next.
  EXPECT_NEAR((r.samples[3].e_end - r.samples[4].e_start).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.outside_box, 0);
  EXPECT_LT(std::abs(r.final_error.y()), 2.0);
}

TEST(EpisodeRunner, CutsAtTheRadiusAndHoldsAtTheEndOfAnOpenPath)
{
  const EpisodeRunner runner(straight());
  auto bs = control::make_baseline("bs", InputBox{});
  EpisodeSettings s;
  s.e0 = {0.0, 250.0, 0.0};
  s.cut_radius = 200.0;
  EpisodeResult r = runner.run(*bs, s);
  EXPECT_TRUE(r.cut);
  EXPECT_EQ(r.duration, 0.0);
  s = EpisodeSettings{};
  s.s0 = 3900.0;
  s.duration = 20.0;
  r = runner.run(*bs, s);
  EXPECT_TRUE(r.path_end);
}

TEST(EpisodeRunner, SampleSpacingLeavesGaps)
{
  const EpisodeRunner runner(straight());
  control::IrlController c(lqr_policy());
  EpisodeSettings s;
  s.duration = 10.0;
  s.sample_interval = 0.2;
  s.sample_spacing = 1.0;
  EXPECT_EQ(runner.run(c, s).samples.size(), 10u);
  s.sample_interval = 0.03;
  EXPECT_THROW(runner.run(c, s), std::invalid_argument);
}

TEST(TrackingEvaluation, BaselinesConvergeFromModestStartsAndStartsAreReproducible)
{
  const path::Path p = straight();
  const EpisodeRunner runner(p);
  TrackingSettings ts;
  ts.starts = 10;
  ts.box = StartBox{20, 20, 1.0};
  const auto starts = random_starts(p, ts);
  const auto again = random_starts(p, ts);
  ASSERT_EQ(starts.size(), 10u);
  EXPECT_EQ(starts[7].e0, again[7].e0);
  for (const auto& st : starts) EXPECT_LE(st.s0, p.length() - 19.0 * 70.0);
  auto bs = control::make_baseline("bs", InputBox{});
  const TrackingSummary sum = evaluate_tracking(runner, *bs, starts, ts);
  EXPECT_EQ(sum.converged, 10);
  EXPECT_GT(sum.mean_cost, 0.0);
  EXPECT_GE(sum.worst_cost, sum.mean_cost);
}

}  // namespace
}  // namespace curvetrack::learning
