// Baselines and the learned controller behind one interface: on-path behaviour, saturation, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "control/controller_factory.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {
namespace {

path::Path straight_east() { return path::Path({{0, 0}, {500, 0}, {1000, 0}, {1500, 0}, {2000, 0}}, false); }

ControlContext on_path_context(const path::Path& p, double s, Eigen::Vector3d e = Eigen::Vector3d::Zero())
{
  ControlContext c;
  c.vtp = p.at(s);
  c.vehicle = pose_from_error(e, c.vtp);
  c.v_d = 19.0;
  c.path = &p;
  c.u_bar = feedforward(c.v_d, c.vtp.kappa);
  c.airspeed = c.v_d;
  c.ground_velocity = c.v_d * Eigen::Vector2d(std::cos(c.vehicle.psi), std::sin(c.vehicle.psi));
  return c;
}

TEST(Baselines, OnThePathAtTheVtpEachCommandsTheFeedForward)
{
  const path::Path p = straight_east();
  for (const std::string& kind : baseline_kinds()) {
    auto c = make_baseline(kind, InputBox{});
    const ControlCommand cmd = c->compute(on_path_context(p, 700.0));
    EXPECT_NEAR(cmd.u_v, 19.0, 1e-6) << kind;
    EXPECT_NEAR(cmd.u_w, 0.0, 1e-6) << kind;
    EXPECT_EQ(to_string(c->kind()), kind);
  }
}

TEST(Baselines, SteerBackTowardsThePathAndStayInTheBox)
{
  const path::Path p = straight_east();
  for (const std::string& kind : baseline_kinds()) {
    auto c = make_baseline(kind, InputBox{});
    // 30 m left of the path heading along it: every law must turn right (u_w < 0).
    const ControlCommand left = c->compute(on_path_context(p, 700.0, {0.0, 30.0, 0.0}));
    EXPECT_LT(left.u_w, 0.0) << kind;
    c->reset();
    const ControlCommand right = c->compute(on_path_context(p, 700.0, {0.0, -30.0, 0.0}));
    EXPECT_GT(right.u_w, 0.0) << kind;
    c->reset();
    const ControlCommand far = c->compute(on_path_context(p, 700.0, {-200.0, 250.0, 3.0}));
    EXPECT_TRUE(c->box().contains(far.u_v, far.u_w)) << kind;
  }
}

TEST(Baselines, NeedThePathAndRefuseBadGains)
{
  auto c = make_baseline("plos", InputBox{});
  ControlContext no_path;
  EXPECT_THROW(c->compute(no_path), std::invalid_argument);
  EXPECT_THROW(make_baseline("pid", InputBox{}), std::invalid_argument);
  PlosParams bad;
  bad.look_ahead = -1.0;
  EXPECT_THROW(PlosController(bad, InputBox{}), std::invalid_argument);
  BacksteppingParams bs;
  bs.k_psi = NAN;
  EXPECT_THROW(BacksteppingController(bs, InputBox{}), std::invalid_argument);
}

TEST(IrlController, RefusesAMismatchedPolicy)
{
  CriticPolicy p;
  p.basis = make_basis("paper9");
  p.weights = Eigen::VectorXd::Ones(6);
  EXPECT_THROW(IrlController{p}, std::invalid_argument);
  p.weights = Eigen::VectorXd::Ones(9);
  p.weights[3] = NAN;
  EXPECT_THROW(IrlController{p}, std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::control
