#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "learning/lqr.hpp"

namespace curvetrack::learning {
namespace {

TEST(Care, SolvesTheLinearisedErrorDynamicsAndAgreesWithTheScalarCase)
{
  const CareSolution s = solve_care(linearised_error_A(19.0), linearised_error_B(), Eigen::Matrix3d::Identity(), Eigen::Matrix2d::Identity());
  EXPECT_LT(s.residual, 1e-10);
  // The along-track channel decouples: x' = u, cost x^2 + u^2 -> P = 1.
  EXPECT_NEAR(s.P(0, 0), 1.0, 1e-10);
  EXPECT_NEAR(s.P(0, 1), 0.0, 1e-10);
  EXPECT_NEAR(s.P(0, 2), 0.0, 1e-10);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.P).eigenvalues().minCoeff(), 0.0);
  // The lateral channel y' = v psi, psi' = w is a scaled double integrator: with z = (y, psi),
  // P22 (y-y) = sqrt(2 sqrt(q_y r) ... ) checked through the residual of its 2x2 CARE instead.
  Eigen::Matrix2d A2;
  A2 << 0, 19.0, 0, 0;
  const Eigen::Vector2d B2(0, 1);
  const CareSolution lat = solve_care(A2, B2, Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Identity());
  EXPECT_NEAR((lat.P - s.P.bottomRightCorner(2, 2)).norm(), 0.0, 1e-9);
  // Double integrator x'' = b u, Q = I, R = 1: P11 = sqrt(1 + 2/b)... compare the known closed form
  // for y' = v psi: P = [[sqrt(2/v + 1)... ]] via K: the optimal gain on y is 1 (= sqrt(q_y / r)).
  EXPECT_NEAR(lat.K(0, 0), 1.0, 1e-9);
}

TEST(Care, RandomStabilisableSystemsHaveSmallResidualAndStableClosedLoop)
{
  std::srand(3);
  for (int i = 0; i < 20; ++i) {
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(4, 4) * 2.0;
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(4, 2);
    const CareSolution s = solve_care(A, B, Eigen::MatrixXd::Identity(4, 4), Eigen::MatrixXd::Identity(2, 2));
    EXPECT_LT(s.residual, 1e-9);
    const Eigen::VectorXcd ev = (A - B * s.K).eigenvalues();
    for (int k = 0; k < 4; ++k) EXPECT_LT(ev[k].real(), 0.0);
  }
}

TEST(Care, RefusesUnstabilisableSystemsAndBadWeights)
{
  // psi' = 0 with no input on it, and it is penalised: no stabilising solution.
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  const Eigen::Vector2d B(1, 0);
  EXPECT_THROW(solve_care(A, B, Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Identity()), std::runtime_error);
  EXPECT_THROW(solve_care(A, B, -Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Identity()), std::invalid_argument);
  EXPECT_THROW(solve_care(A, B, Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Zero()), std::invalid_argument);
  EXPECT_THROW(solve_care(A, Eigen::Vector3d(1, 0, 0), Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Identity()), std::invalid_argument);
}

TEST(Lyapunov, SolvesTheLinearPolicyValue)
{
  Eigen::Matrix2d Ac;
  Ac << -1.0, 2.0, 0.0, -3.0;
  const Eigen::Matrix2d M = Eigen::Matrix2d::Identity();
  const Eigen::MatrixXd P = solve_lyapunov(Ac, M);
  EXPECT_NEAR((Ac.transpose() * P + P * Ac + M).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace curvetrack::learning
