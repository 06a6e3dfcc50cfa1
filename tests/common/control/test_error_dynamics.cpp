// The Frenet error dynamics f_e + g_e u against finite differences of the kinematic model with a
// VTP moving along a circle (exact reference motion).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/frenet.hpp"
#include "core/angles.hpp"
#include "model/kinematic_model.hpp"

namespace curvetrack::control {
namespace {

// VTP on a circle of signed curvature kappa through the origin heading +x, at speed v_d.
path::PathPoint circle_vtp(double kappa, double v_d, double t)
{
  const double s = v_d * t;
  path::PathPoint p;
  p.s = s;
  p.kappa = kappa;
  p.psi = wrap_angle(kappa * s);
  if (std::abs(kappa) < 1e-12) {
    p.x = s;
  } else {
    p.x = std::sin(kappa * s) / kappa;
    p.y = (1.0 - std::cos(kappa * s)) / kappa;
  }
  return p;
}

TEST(ErrorDynamics, MatchesFiniteDifferencesOfTheKinematicModel)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const model::KinematicModel model;
  for (int i = 0; i < 500; ++i) {
    const double v_d = 19.0 + 3.0 * uni(rng);
    const double kappa = 0.02 * uni(rng);
    const double t0 = 10.0 * std::abs(uni(rng));
    const Eigen::Vector3d e(50.0 * uni(rng), 50.0 * uni(rng), 3.0 * uni(rng));
    const Eigen::Vector2d u(19.0 + 5.0 * uni(rng), 0.6 * uni(rng));
    const PlanarPose start = pose_from_error(e, circle_vtp(kappa, v_d, t0));
    const PlanarPose p0{start.x, start.y, start.psi};
    const double h = 1e-4;
    const PlanarPose pf = model.step(p0, u[0], u[1], h);
    // Backward: the kinematics are reversible with negated inputs.
    const PlanarPose pb = model.step(p0, -u[0], -u[1], h);
    const Eigen::Vector3d ef = frenet_error({pf.x, pf.y, pf.psi}, circle_vtp(kappa, v_d, t0 + h));
    const Eigen::Vector3d eb = frenet_error({pb.x, pb.y, pb.psi}, circle_vtp(kappa, v_d, t0 - h));
    Eigen::Vector3d fd = (ef - eb) / (2.0 * h);
    fd.z() = wrap_angle(ef.z() - eb.z()) / (2.0 * h);
    const Eigen::Vector3d analytic = error_rate(e, v_d, kappa, u);
    EXPECT_NEAR((fd - analytic).norm(), 0.0, 1e-5 * (1.0 + analytic.norm())) << "case " << i;
  }
}

TEST(ErrorDynamics, FrenetErrorAndPoseFromErrorAreInverse)
{
  path::PathPoint vtp;
  vtp.x = 10.0;
  vtp.y = -4.0;
  vtp.psi = 2.5;
  const Eigen::Vector3d e(3.0, -7.0, -3.0);
  const Eigen::Vector3d back = frenet_error(pose_from_error(e, vtp), vtp);
  EXPECT_NEAR((back - e).norm(), 0.0, 1e-12);
  // + y_e = left of the path: a pose 5 m to the left of a VTP heading north is at x = -5.
  path::PathPoint north;
  north.psi = kPi / 2;
  const PlanarPose left = pose_from_error(Eigen::Vector3d(0.0, 5.0, 0.0), north);
  EXPECT_NEAR(left.x, -5.0, 1e-12);
  EXPECT_NEAR(left.y, 0.0, 1e-12);
}

TEST(ErrorDynamics, InputMatrixIsTheKnownG)
{
  const Eigen::Vector3d e(1.0, 2.0, 0.3);
  const auto g = error_input_matrix(e);
  EXPECT_DOUBLE_EQ(g(0, 0), std::cos(0.3));
  EXPECT_DOUBLE_EQ(g(1, 0), std::sin(0.3));
  EXPECT_DOUBLE_EQ(g(2, 1), 1.0);
  EXPECT_DOUBLE_EQ(g(0, 1) + g(1, 1) + g(2, 0), 0.0);
}

}  // namespace
}  // namespace curvetrack::control
