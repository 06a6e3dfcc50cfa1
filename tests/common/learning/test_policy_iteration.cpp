// Policy iteration on the kinematic model, in the regime where it is a linear-quadratic problem
// (small errors on a straight path, a box so wide the tanh never bends): it must converge to the
// Riccati solution of the linearised error dynamics.
#include <gtest/gtest.h>

#include "learning/lqr.hpp"
#include "learning/policy_iteration.hpp"

namespace curvetrack::learning {
namespace {

TEST(PolicyIteration, ConvergesToTheRiccatiSolutionInTheLinearQuadraticRegime)
{
  const path::Path straight({{0, 0}, {1000, 0}, {2000, 0}, {3000, 0}, {4000, 0}}, false);
  std::shared_ptr<const control::CriticBasis> basis = control::make_basis("quadratic6");
  PolicyIterationSettings s;
  s.box = InputBox{1.0, 1000.0, 50.0};
  s.starts = StartBox{0.005, 0.005, 0.0005};  // small enough that sin, cos and tanh are linear
  s.batch_size = 100;
  s.interval = 0.1;
  s.sample_spacing = 0.3;
  s.episode_duration = 6.0;
  s.max_iterations = 15;
  s.tolerance = 1e-2;
  s.seed = 5;
  const PolicyIteration pi(straight, basis, s);
  const CareSolution care = solve_care(linearised_error_A(19.0), linearised_error_B(), Eigen::Matrix3d::Identity(), Eigen::Matrix2d::Identity());
  const Eigen::VectorXd optimum = basis->weights_from_quadratic(care.P);
  const Eigen::VectorXd W0 = basis->weights_from_quadratic(3.0 * care.P);  // admissible, far from optimal
  const TrainingResult r = pi.run(W0);
  ASSERT_TRUE(r.converged) << "iterations " << r.iterations;
  EXPECT_LT((r.weights - optimum).norm(), 0.01 * optimum.norm()) << r.weights.transpose() << "\n" << optimum.transpose();
  EXPECT_GT((W0 - optimum).norm(), 0.5 * optimum.norm());
  for (const auto& rec : r.history) EXPECT_TRUE(rec.accepted) << rec.reason;
}

TEST(PolicyIteration, LqrInitialWeightsAreAdmissibleOnTheStraightPath)
{
  const path::Path straight({{0, 0}, {1000, 0}, {2000, 0}, {3000, 0}, {4000, 0}}, false);
  std::shared_ptr<const control::CriticBasis> basis = control::make_basis("trig9", {50.0});
  PolicyIterationSettings s;
  s.starts = StartBox{20.0, 20.0, 1.0};
  const PolicyIteration pi(straight, basis, s);
  const Eigen::VectorXd W = lqr_initial_weights(*basis, 19.0, s.cost);
  const TrackingSummary probe = pi.probe(W, 20, 3);
  EXPECT_EQ(probe.converged, 20);
  EXPECT_EQ(probe.outside_box, 0);
}

TEST(PolicyIteration, RefusesBadSettings)
{
  const path::Path straight({{0, 0}, {1000, 0}, {2000, 0}, {3000, 0}}, false);
  PolicyIterationSettings s;
  s.interval = 0.03;  // not a multiple of dt = 0.02
  EXPECT_THROW(PolicyIteration(straight, control::make_basis("paper9"), s), std::invalid_argument);
  s = PolicyIterationSettings{};
  s.v_d = 30.0;  // outside the speed box
  EXPECT_THROW(PolicyIteration(straight, control::make_basis("paper9"), s), std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::learning
