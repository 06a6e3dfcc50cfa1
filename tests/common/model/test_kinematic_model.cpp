// The kinematic model (46) with RK4 and zero-order hold against its exact solution.
#include <gtest/gtest.h>

#include <cmath>

#include "model/kinematic_model.hpp"

namespace curvetrack::model {
namespace {

TEST(KinematicModel, Rk4FollowsTheExactArcUnderConstantInputs)
{
  const KinematicModel m;
  const double v = 19.0, w = 0.4, dt = 0.02;
  PlanarPose p{1.0, -2.0, 0.3};
  const PlanarPose p0 = p;
  const int steps = 3000;  // 60 s, several turns
  for (int k = 0; k < steps; ++k) p = m.step(p, v, w, dt);
  const double t = steps * dt;
  const double R = v / w;
  const double x = p0.x + R * (std::sin(p0.psi + w * t) - std::sin(p0.psi));
  const double y = p0.y - R * (std::cos(p0.psi + w * t) - std::cos(p0.psi));
  EXPECT_NEAR(p.x, x, 1e-6);
  EXPECT_NEAR(p.y, y, 1e-6);
  EXPECT_NEAR(p.psi, p0.psi + w * t, 1e-10);  // rounding over 3000 steps
}

TEST(KinematicModel, StraightLineIsExactAndSubstepsAgree)
{
  const KinematicModel one, four(KinematicModelParams{4});
  const PlanarPose a = one.step(PlanarPose{0, 0, 0.5}, 20.0, 0.0, 0.1);
  EXPECT_NEAR(a.x, 2.0 * std::cos(0.5), 1e-14);
  EXPECT_NEAR(a.y, 2.0 * std::sin(0.5), 1e-14);
  const PlanarPose b = one.step(PlanarPose{0, 0, 0.5}, 20.0, 0.5, 1.0);
  const PlanarPose c = four.step(PlanarPose{0, 0, 0.5}, 20.0, 0.5, 1.0);
  EXPECT_NEAR(b.x, c.x, 1e-3);
  EXPECT_GT(std::abs(b.x - c.x), 0.0);  // RK4 at a 1 s step is not exact: sub-steps change it
}

TEST(KinematicModel, RefusesBadSteps)
{
  const KinematicModel m;
  EXPECT_THROW(m.step(PlanarPose{}, 19.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(m.step(PlanarPose{}, 19.0, 0.0, NAN), std::invalid_argument);
  EXPECT_THROW(KinematicModel(KinematicModelParams{0}), std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::model
