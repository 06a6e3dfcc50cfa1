// Lemma 1: the tanh policy keeps every command inside the box, picking the bound by sign.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/critic_basis.hpp"
#include "control/irl_controller.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {
namespace {

TEST(Lemma1, EveryCommandInsideTheBoxAndBoundPickedBySign)
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const InputBox boxes[2] = {InputBox{14.0, 24.0, 0.6}, InputBox{10.0, 18.0, 0.6}};
  const double speeds[2] = {19.0, 15.0};
  const auto paper9 = std::shared_ptr<const CriticBasis>(make_basis("paper9"));
  const auto trig9 = std::shared_ptr<const CriticBasis>(make_basis("trig9", {50.0}));
  int strictly_checked = 0, on_bound = 0;
  for (int i = 0; i < 100000; ++i) {
    const int b = i % 2;
    const InputBox& box = boxes[b];
    // Curvature anywhere Assumption 1 allows (|v_d kappa| < w_max), weights of any sign and scale.
    const double kappa = 0.999 * uni(rng) * box.w_max / speeds[b];
    const Eigen::Vector3d e(300.0 * uni(rng), 300.0 * uni(rng), kPi * uni(rng));
    const double scale = std::pow(10.0, 3.0 * uni(rng));
    CriticPolicy p;
    p.basis = (i % 4 < 2) ? paper9 : trig9;
    p.weights = scale * Eigen::VectorXd::NullaryExpr(9, [&]() { return uni(rng); });
    p.box = box;
    p.cost.r = Eigen::Vector2d(0.1 + uni(rng) * uni(rng) + 1.0, 0.1 + std::abs(uni(rng)));
    const PolicyCommand c = p.command(e, speeds[b], kappa);
    ASSERT_TRUE(box.contains(c.u[0], c.u[1])) << "case " << i << ": u = " << c.u.transpose();
    const Eigen::Vector2d a = value_gradient_projection(e, p.basis->value_gradient(e, p.weights));
    const FeedbackBounds bounds = feedback_bounds(c.u_bar, box);
    for (int j = 0; j < 2; ++j) {
      if (a[j] > 0.0) {
        ASSERT_LE(c.u_tilde[j], 0.0);
        ASSERT_EQ(c.lambda[j], bounds.below[j]) << "a > 0 must use the lower room u_bar - u_min";
      } else {
        ASSERT_GE(c.u_tilde[j], 0.0);
        ASSERT_EQ(c.lambda[j], bounds.above[j]) << "a <= 0 must use the upper room u_max - u_bar";
      }
      const double D = std::abs(a[j]) / (2.0 * c.lambda[j] * p.cost.r[j]);
      if (D < 15.0) {  // tanh(D) < 1 in double: the command must be strictly inside
        ASSERT_GT(c.u[j], box.u_min(j)) << "case " << i;
        ASSERT_LT(c.u[j], box.u_max(j)) << "case " << i;
        ++strictly_checked;
      } else {
        ++on_bound;
      }
    }
  }
  // Both regimes were exercised.
  EXPECT_GT(strictly_checked, 50000);
  EXPECT_GT(on_bound, 1000);
}

TEST(Lemma1, SaturatedCommandEqualsTheBoundNeverBeyond)
{
  // u_bar + lam * 1.0 would round past 0.6 for this u_bar; the policy must not.
  const InputBox box{14.0, 24.0, 0.6};
  const Eigen::Vector2d u_bar(19.0, 0.1 * 3.0);
  const FeedbackBounds bounds = feedback_bounds(u_bar, box);
  const PolicyCommand up = tanh_policy(Eigen::Vector2d(-1e9, -1e9), u_bar, bounds, Eigen::Vector2d::Ones());
  EXPECT_EQ(up.u[0], 24.0);
  EXPECT_EQ(up.u[1], 0.6);
  const PolicyCommand down = tanh_policy(Eigen::Vector2d(1e9, 1e9), u_bar, bounds, Eigen::Vector2d::Ones());
  EXPECT_EQ(down.u[0], 14.0);
  EXPECT_EQ(down.u[1], -0.6);
}

TEST(Lemma1, ZeroGradientGivesTheFeedForward)
{
  const InputBox box{14.0, 24.0, 0.6};
  const Eigen::Vector2d u_bar(19.0, 0.05);
  const PolicyCommand c = tanh_policy(Eigen::Vector2d::Zero(), u_bar, feedback_bounds(u_bar, box), Eigen::Vector2d::Ones());
  EXPECT_NEAR(c.u[0], 19.0, 1e-14);
  EXPECT_NEAR(c.u[1], 0.05, 1e-14);
}

}  // namespace
}  // namespace curvetrack::control
