// Policy evaluation on a linear-quadratic problem whose value the Lyapunov/Riccati equations give
// exactly: least squares recovers it; the gradient rule moves towards it; bad batches are refused.
#include <gtest/gtest.h>

#include <random>

#include "control/critic_basis.hpp"
#include "learning/lqr.hpp"
#include "learning/policy_evaluation.hpp"

namespace curvetrack::learning {
namespace {

// Exact IRL samples of x' = (A - B K) x with running cost x' M x, by fine RK4 on (x, integral).
std::vector<IrlSample> linear_samples(const Eigen::Matrix3d& Ac, const Eigen::Matrix3d& M, int n, double T, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<IrlSample> out;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector4d z;
    z << 10 * uni(rng), 10 * uni(rng), 1.0 * uni(rng), 0.0;
    IrlSample s;
    s.e_start = z.head<3>();
    auto f = [&](const Eigen::Vector4d& q) {
      Eigen::Vector4d d;
      d.head<3>() = Ac * q.head<3>();
      d[3] = q.head<3>().dot(M * q.head<3>());
      return d;
    };
    const int steps = 200;
    const double h = T / steps;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector4d k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
      z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    s.e_end = z.head<3>();
    s.rho = z[3];
    s.interval = T;
    out.push_back(s);
  }
  return out;
}

struct LinearProblem {
  Eigen::Matrix3d Ac, M, P;
};

LinearProblem non_optimal_linear_policy()
{
  const Eigen::Matrix3d A = linearised_error_A(19.0);
  const Eigen::Matrix<double, 3, 2> B = linearised_error_B();
  const CareSolution care = solve_care(A, B, Eigen::Matrix3d::Identity(), Eigen::Matrix2d::Identity());
  const Eigen::Matrix<double, 2, 3> K = 1.7 * care.K;  // stabilising, not optimal
  LinearProblem p;
  p.Ac = A - B * K;
  p.M = Eigen::Matrix3d::Identity() + K.transpose() * K;
  p.P = solve_lyapunov(p.Ac, p.M);
  return p;
}

TEST(LeastSquares, RecoversTheExactValueOfALinearPolicy)
{
  const LinearProblem lp = non_optimal_linear_policy();
  const auto basis = control::make_basis("quadratic6");
  const auto batch = linear_samples(lp.Ac, lp.M, 60, 0.1, 1);
  const EvaluationResult r = evaluate_least_squares(*basis, Eigen::VectorXd::Zero(6), batch, LeastSquaresParams{});
  ASSERT_TRUE(r.accepted) << r.reason;
  const Eigen::VectorXd expected = basis->weights_from_quadratic(lp.P);
  EXPECT_NEAR((r.weights - expected).norm(), 0.0, 1e-6 * expected.norm()) << r.weights.transpose() << "\n" << expected.transpose();
  EXPECT_LT(r.relative_residual, 1e-8);
  EXPECT_GT(r.condition, 1.0);
}

TEST(LeastSquares, RelativeWeightingStillRecoversAnExactValueAndReportsThePlainResidual)
{
  // Exact samples have a zero residual under any weighting: rho_scale changes which samples decide
  // an inexact fit, never an exact one.
  const LinearProblem lp = non_optimal_linear_policy();
  const auto basis = control::make_basis("quadratic6");
  auto batch = linear_samples(lp.Ac, lp.M, 60, 0.1, 1);
  LeastSquaresParams params;
  params.rho_scale = 0.5;
  EvaluationResult r = evaluate_least_squares(*basis, Eigen::VectorXd::Zero(6), batch, params);
  ASSERT_TRUE(r.accepted) << r.reason;
  const Eigen::VectorXd expected = basis->weights_from_quadratic(lp.P);
  EXPECT_NEAR((r.weights - expected).norm(), 0.0, 1e-6 * expected.norm());
  // One corrupted large-cost sample: plain least squares follows it, the weighted fit much less.
  batch[7].rho *= 50.0;
  const EvaluationResult plain = evaluate_least_squares(*basis, Eigen::VectorXd::Zero(6), batch, LeastSquaresParams{});
  r = evaluate_least_squares(*basis, Eigen::VectorXd::Zero(6), batch, params);
  ASSERT_TRUE(plain.accepted && r.accepted);
  EXPECT_LT((r.weights - expected).norm(), 0.5 * (plain.weights - expected).norm());
  EXPECT_GT(r.relative_residual, 0.0);
  EXPECT_DOUBLE_EQ(sample_weight(2.0, 1.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(sample_weight(-2.0, 1.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(sample_weight(5.0, 0.0), 1.0);
  params.rho_scale = -1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

TEST(LeastSquares, RefusesTooFewSamplesAndIllConditionedBatches)
{
  const LinearProblem lp = non_optimal_linear_policy();
  const auto basis = control::make_basis("quadratic6");
  auto batch = linear_samples(lp.Ac, lp.M, 8, 0.1, 2);
  const Eigen::VectorXd W = Eigen::VectorXd::Constant(6, 0.5);
  EvaluationResult r = evaluate_least_squares(*basis, W, batch, LeastSquaresParams{});
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.weights, W);
  // Starts all on one line through the origin: the quadratic features are collinear.
  batch = linear_samples(lp.Ac, lp.M, 40, 0.1, 3);
  for (auto& s : batch) {
    s.e_start = Eigen::Vector3d(1.0, 2.0, 0.1) * s.e_start.x();
    s.e_end = 1.0001 * s.e_start;
  }
  r = evaluate_least_squares(*basis, W, batch, LeastSquaresParams{});
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("condition"), std::string::npos) << r.reason;
  EXPECT_EQ(r.weights, W);
}

TEST(GradientRule, IsThePaperUpdateAndReducesTheResidual)
{
  const LinearProblem lp = non_optimal_linear_policy();
  const auto basis = control::make_basis("quadratic6");
  const auto batch = linear_samples(lp.Ac, lp.M, 50, 0.1, 4);
  const Eigen::VectorXd W0 = Eigen::VectorXd::Zero(6);
  GradientRuleParams g;
  g.alpha = 0.5;
  const EvaluationResult one = evaluate_gradient(*basis, W0, batch, g);
  // (44) by hand.
  Eigen::VectorXd step = Eigen::VectorXd::Zero(6);
  for (const auto& s : batch) {
    const Eigen::VectorXd ds = basis->features(s.e_end) - basis->features(s.e_start);
    const double n = ds.squaredNorm() + 1.0;
    step += ds / (n * n) * (s.rho + W0.dot(ds));
  }
  EXPECT_NEAR((one.weights - (W0 - 0.5 / 50.0 * step)).norm(), 0.0, 1e-12);
  g.passes = 2000;
  const EvaluationResult many = evaluate_gradient(*basis, W0, batch, g);
  EXPECT_LT(many.relative_residual, 0.5 * one.relative_residual);
}

TEST(Convergence, IsTheNormOfTheStep)
{
  Eigen::VectorXd a(2), b(2);
  a << 1, 1;
  b << 1, 1.0005;
  EXPECT_TRUE(weights_converged(a, b, 1e-3));
  EXPECT_FALSE(weights_converged(a, b, 1e-4));
  EXPECT_EQ(parse_update_rule("gradient"), UpdateRule::gradient);
  EXPECT_THROW(parse_update_rule("sgd"), std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::learning
