#include <gtest/gtest.h>

#include "path/vtp.hpp"
#include "path_fixtures.hpp"

using namespace curvetrack::path;
namespace fixtures = curvetrack::path::testing;

TEST(Vtp, MovesAtConstantSpeedFromS0AtT0)
{
  const Path path(fixtures::training_points(), false);
  const VirtualTargetPoint vtp(path, 19.0, 100.0, 5.0);
  const VtpState at_start = vtp.at(5.0);
  EXPECT_DOUBLE_EQ(at_start.point.s, 100.0);
  EXPECT_DOUBLE_EQ(at_start.travelled, 0.0);
  EXPECT_FALSE(at_start.end_reached);
  const VtpState later = vtp.at(15.0);
  EXPECT_NEAR(later.point.s, 290.0, 1e-12);
  EXPECT_NEAR(later.travelled, 190.0, 1e-12);
  const PathPoint expected = path.at(290.0);
  EXPECT_DOUBLE_EQ(later.point.x, expected.x);
  EXPECT_DOUBLE_EQ(later.point.y, expected.y);
  EXPECT_DOUBLE_EQ(later.point.psi, expected.psi);
  EXPECT_DOUBLE_EQ(later.point.kappa, expected.kappa);
}

TEST(Vtp, HoldsAtTheEndOfAnOpenPath)
{
  const Path path(fixtures::training_points(), false);
  const VirtualTargetPoint vtp(path, 20.0);
  const double t_end = path.length() / 20.0;
  EXPECT_FALSE(vtp.at(t_end - 0.01).end_reached);
  const VtpState end = vtp.at(t_end + 0.01);
  EXPECT_TRUE(end.end_reached);
  EXPECT_DOUBLE_EQ(end.point.s, path.length());
  const VtpState much_later = vtp.at(10.0 * t_end);
  EXPECT_TRUE(much_later.end_reached);
  EXPECT_DOUBLE_EQ(much_later.point.x, end.point.x);
  EXPECT_DOUBLE_EQ(much_later.point.y, end.point.y);
  // Before t0 an open path holds at its start.
  const VtpState before = vtp.at(-3.0);
  EXPECT_DOUBLE_EQ(before.point.s, 0.0);
  EXPECT_FALSE(before.end_reached);
}

TEST(Vtp, LoopsOnAClosedPath)
{
  const Path path(fixtures::circle_points(12, 300.0), true);
  const double length = path.length();
  const VirtualTargetPoint vtp(path, 15.0, length - 30.0, 0.0);
  const VtpState before_seam = vtp.at(1.0);
  EXPECT_NEAR(before_seam.point.s, length - 15.0, 1e-9);
  EXPECT_EQ(before_seam.lap, 0);
  const VtpState after_seam = vtp.at(3.0);
  EXPECT_NEAR(after_seam.point.s, 15.0, 1e-9);
  EXPECT_EQ(after_seam.lap, 1);
  EXPECT_FALSE(after_seam.end_reached);
  const VtpState laps = vtp.at((2.0 * length + 30.0 + 40.0) / 15.0);
  EXPECT_NEAR(laps.point.s, 40.0, 1e-8);
  EXPECT_EQ(laps.lap, 3);
  // s0 wraps too.
  const VirtualTargetPoint wrapped(path, 15.0, length + 10.0, 0.0);
  EXPECT_NEAR(wrapped.at(0.0).point.s, 10.0, 1e-9);
}

TEST(Vtp, RestartAndRefusals)
{
  const Path path(fixtures::training_points(), false);
  VirtualTargetPoint vtp(path, 19.0);
  vtp.restart(50.0, 100.0);
  EXPECT_NEAR(vtp.at(101.0).point.s, 69.0, 1e-12);
  EXPECT_THROW(VirtualTargetPoint(path, 0.0), std::invalid_argument);
  EXPECT_THROW(VirtualTargetPoint(path, -1.0), std::invalid_argument);
  EXPECT_THROW(VirtualTargetPoint(path, NAN), std::invalid_argument);
  EXPECT_THROW(VirtualTargetPoint(path, 19.0, -1.0), std::invalid_argument);
  EXPECT_THROW(VirtualTargetPoint(path, 19.0, path.length() + 1.0), std::invalid_argument);
  EXPECT_THROW(VirtualTargetPoint(path, 19.0, 0.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(vtp.restart(NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(vtp.at(NAN), std::invalid_argument);
}
