// The input cost U: closed form against quadrature, the sign-dependent bound, the value at the bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/cost.hpp"

namespace curvetrack::control {
namespace {

TEST(InputCost, ClosedFormMatchesQuadrature)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double lam = 0.05 + 10.0 * uni(rng);
    const double r = 0.1 + 5.0 * uni(rng);
    const double u = (2.0 * uni(rng) - 1.0) * 0.999 * lam;
    const double closed = input_cost_1d(u, lam, r);
    const double quad = input_cost_1d_quadrature(u, lam, r, 400);
    EXPECT_NEAR(closed, quad, 1e-7 * (1.0 + std::abs(quad))) << "u = " << u << " lam = " << lam;
    // And against the textbook form 2 lam r u atanh(u/lam) + lam^2 r ln(1 - u^2/lam^2).
    const double textbook = 2 * lam * r * u * std::atanh(u / lam) + lam * lam * r * std::log(1 - u * u / (lam * lam));
    EXPECT_NEAR(closed, textbook, 1e-9 * (1.0 + std::abs(textbook)));
  }
}

TEST(InputCost, IsNearlyQuadraticForSmallInputsAndFiniteAtTheBound)
{
  EXPECT_NEAR(input_cost_1d(1e-3, 5.0, 2.0), 2.0 * 1e-6, 1e-12);
  EXPECT_NEAR(input_cost_1d(5.0, 5.0, 2.0), 2.0 * 25.0 * 2.0 * std::log(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(input_cost_1d(0.0, 5.0, 2.0), 0.0);
}

TEST(InputCost, BoundPickedBySignOfTheFeedback)
{
  const InputBox box{14.0, 24.0, 0.6};
  const Eigen::Vector2d u_bar(20.0, 0.1);  // room below: 6, 0.7; above: 4, 0.5
  const FeedbackBounds b = feedback_bounds(u_bar, box);
  EXPECT_DOUBLE_EQ(b.for_sign(0, -1.0), 6.0);
  EXPECT_DOUBLE_EQ(b.for_sign(0, 1.0), 4.0);
  EXPECT_NEAR(b.for_sign(1, -0.1), 0.7, 1e-15);
  EXPECT_NEAR(b.for_sign(1, 0.1), 0.5, 1e-15);
  const Eigen::Vector2d r(1.0, 1.0);
  EXPECT_NEAR(input_cost(Eigen::Vector2d(-3.0, 0.0), b, r), input_cost_1d(-3.0, 6.0, 1.0), 1e-12);
  EXPECT_NEAR(input_cost(Eigen::Vector2d(3.0, 0.0), b, r), input_cost_1d(3.0, 4.0, 1.0), 1e-12);
  EXPECT_GT(input_cost(Eigen::Vector2d(3.0, 0.0), b, r), input_cost(Eigen::Vector2d(-3.0, 0.0), b, r));
}

TEST(StateCost, IsTheQuadraticForm)
{
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  Q(0, 1) = Q(1, 0) = 0.5;
  EXPECT_DOUBLE_EQ(state_cost(Eigen::Vector3d(1, 2, 3), Q), 1 + 4 + 9 + 2 * 0.5 * 2);
  CostWeights bad;
  bad.r = Eigen::Vector2d(1.0, 0.0);
  EXPECT_FALSE(bad.validation_error().empty());
  EXPECT_TRUE(CostWeights{}.validation_error().empty());
}

TEST(HeadingRateCost, PricesTheRatesDeviationFromTheFeedforwardAndVanishesOnIt)
{
  EXPECT_DOUBLE_EQ(heading_rate_cost(0.3, 0.1, 2.0), 2.0 * 0.2 * 0.2);
  EXPECT_DOUBLE_EQ(heading_rate_cost(-0.1, 0.1, 2.0), heading_rate_cost(0.3, 0.1, 2.0));  // symmetric about u_bar_w
  EXPECT_DOUBLE_EQ(heading_rate_cost(0.25, 0.25, 50.0), 0.0);  // turning with the path costs nothing
  EXPECT_DOUBLE_EQ(heading_rate_cost(0.5, 0.0, 0.0), 0.0);     // weight 0: the paper's cost
}

}  // namespace
}  // namespace curvetrack::control
