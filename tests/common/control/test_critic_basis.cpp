// Critic bases: Jacobians against finite differences, the quadratic mapping, the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/critic_basis.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {
namespace {

std::vector<std::unique_ptr<CriticBasis>> all_bases()
{
  std::vector<std::unique_ptr<CriticBasis>> out;
  out.push_back(make_basis("paper9"));
  out.push_back(make_basis("quadratic6"));
  out.push_back(make_basis("trig9", {50.0}));
  out.push_back(make_basis("trig10", {50.0}));
  return out;
}

TEST(CriticBasis, RegistryKnowsEveryBasisAndEachMatchesItsJacobian)
{
  EXPECT_EQ(known_bases().size(), all_bases().size());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const auto& basis : all_bases()) {
    EXPECT_EQ(static_cast<int>(basis->feature_names().size()), basis->size()) << basis->name();
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d e(60 * uni(rng), 60 * uni(rng), 3.0 * uni(rng));
      const Eigen::MatrixXd J = basis->jacobian(e);
      ASSERT_EQ(J.rows(), basis->size());
      ASSERT_EQ(J.cols(), 3);
      for (int k = 0; k < 3; ++k) {
        const double h = k == 2 ? 1e-6 : 1e-4;
        Eigen::Vector3d ep = e, em = e;
        ep[k] += h;
        em[k] -= h;
        const Eigen::VectorXd fd = (basis->features(ep) - basis->features(em)) / (2 * h);
        EXPECT_NEAR((fd - J.col(k)).norm(), 0.0, 1e-5 * (1.0 + J.col(k).norm())) << basis->name() << " column " << k;
      }
    }
  }
}

TEST(CriticBasis, QuadraticMappingReproducesTheQuadraticValueNearZero)
{
  Eigen::Matrix3d P;
  P << 2.0, 0.3, -0.2, 0.3, 5.0, 1.5, -0.2, 1.5, 4.0;
  for (const auto& basis : all_bases()) {
    const Eigen::VectorXd W = basis->weights_from_quadratic(P);
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.7, 0.2), Eigen::Vector3d(-0.1, 0.4, 0.9)}) {
      const Eigen::Vector3d e = 1e-3 * dir;
      EXPECT_NEAR(basis->value(e, W), e.dot(P * e), 1e-3 * e.dot(P * e)) << basis->name();
    }
  }
}

TEST(CriticBasis, Trig9IsContinuousAcrossPlusMinusPiAndPaper9IsNot)
{
  const auto trig = make_basis("trig9", {50.0});
  const auto paper = make_basis("paper9");
  const Eigen::Vector3d a(10.0, -20.0, kPi - 1e-9), b(10.0, -20.0, -kPi + 1e-9);
  EXPECT_NEAR((trig->features(a) - trig->features(b)).norm(), 0.0, 1e-7);
  EXPECT_GT((paper->features(a) - paper->features(b)).norm(), 1.0);
}

TEST(CriticBasis, Trig10IsTrig9PlusTheCubedHeadingTerm)
{
  const auto nine = make_basis("trig9", {40.0});
  const auto ten = make_basis("trig10", {40.0});
  ASSERT_EQ(ten->size(), 10);
  for (const Eigen::Vector3d& e :
       {Eigen::Vector3d(3, -4, 0.2), Eigen::Vector3d(-30, 12, -2.9), Eigen::Vector3d(0, 0, kPi)}) {
    const Eigen::VectorXd f = ten->features(e);
    EXPECT_TRUE(f.head(9).isApprox(nine->features(e))) << e.transpose();
    const double c = 1.0 - std::cos(e.z());
    EXPECT_DOUBLE_EQ(f[9], c * c * c);
  }
  // Flat near the path (psi^6 / 8): it leaves the near-field quadratic alone.
  EXPECT_LT(ten->features(Eigen::Vector3d(0, 0, 0.1))[9], 2e-7);
  EXPECT_EQ(ten->feature_names().back(), "(1-cos(psi))^3");
  EXPECT_THROW(make_basis("trig10"), std::invalid_argument);
}

TEST(CriticBasis, UnknownNamesAndWrongParametersAreRefused)
{
  EXPECT_THROW(make_basis("nope"), std::invalid_argument);
  EXPECT_THROW(make_basis("paper9", {1.0}), std::invalid_argument);
  EXPECT_THROW(make_basis("trig9"), std::invalid_argument);
  EXPECT_THROW(make_basis("trig9", {-1.0}), std::invalid_argument);
  try {
    make_basis("nope");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("paper9"), std::string::npos) << "the message lists the known bases";
  }
}

}  // namespace
}  // namespace curvetrack::control
