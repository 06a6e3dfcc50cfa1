// The progress-adaptive target: it moves at the vehicle's along-track ground speed plus k x_e, never
// backwards, never faster than rate_max; x_e decays as exp(-k t) whatever the ground speed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "path/progress_target.hpp"
#include "path_fixtures.hpp"

using namespace curvetrack::path;
namespace fixtures = curvetrack::path::testing;

namespace {

Eigen::Vector2d tangent_at(const PathPoint& p) { return {std::cos(p.psi), std::sin(p.psi)}; }
Eigen::Vector2d position_of(const PathPoint& p) { return {p.x, p.y}; }

}  // namespace

TEST(ProgressTarget, AVehicleOnTheTargetMovesItAtItsAlongTrackGroundSpeed)
{
  const Path path(fixtures::training_points(), false);
  ProgressTarget target(path, {0.5, 40.0}, 100.0);
  const PathPoint p = target.current().point;
  // 12 m/s along the tangent and 5 m/s across it: only the along-track part moves the target.
  const Eigen::Vector2d normal(-std::sin(p.psi), std::cos(p.psi));
  const Eigen::Vector2d v = 12.0 * tangent_at(p) + 5.0 * normal;
  EXPECT_NEAR(target.rate(position_of(p), v), 12.0, 1e-9);
  // The state at the end of the step: the vehicle has moved on by v dt.
  const VtpState next = target.advance(0.02, position_of(p) + 0.02 * v, v);
  EXPECT_NEAR(next.point.s, 100.0 + 12.0 * 0.02, 1e-9);
  EXPECT_NEAR(next.travelled, 12.0 * 0.02, 1e-9);
}

TEST(ProgressTarget, ClosesTheAlongTrackErrorAtItsGainWhateverTheGroundSpeed)
{
  // A straight stretch (the first leg of the training path): the target chases a vehicle 20 m ahead.
  const Path path(fixtures::training_points(), false);
  for (const double speed : {0.0, 9.0, 15.0}) {
    ProgressTarget target(path, {0.5, 40.0}, 50.0);
    Eigen::Vector2d vehicle = position_of(path.at(70.0));
    const double dt = 0.001;
    for (int k = 0; k < 2000; ++k) {  // 2 s
      const Eigen::Vector2d v = speed * tangent_at(path.at(path.nearest(vehicle.x(), vehicle.y())));
      vehicle += v * dt;
      target.advance(dt, vehicle, v);
    }
    const PathPoint p = target.current().point;
    const double x_e = (vehicle - position_of(p)).dot(tangent_at(p));
    EXPECT_NEAR(x_e, 20.0 * std::exp(-0.5 * 2.0), 0.05) << "ground speed " << speed << " m/s";
  }
}

TEST(ProgressTarget, WaitsForAVehicleBehindButNeverRunsBackwardsAndKeepsItsRateLimit)
{
  const Path path(fixtures::training_points(), false);
  ProgressTarget target(path, {0.5, 40.0}, 200.0);
  const Eigen::Vector2d behind = position_of(path.at(150.0));
  // Behind by 50 m and flying backwards: the target holds.
  EXPECT_DOUBLE_EQ(target.rate(behind, -10.0 * tangent_at(path.at(150.0))), 0.0);
  EXPECT_DOUBLE_EQ(target.advance(1.0, behind, -10.0 * tangent_at(path.at(150.0))).point.s, 200.0);
  // Far ahead: at most rate_max.
  const Eigen::Vector2d ahead = position_of(path.at(400.0));
  EXPECT_DOUBLE_EQ(target.rate(ahead, 15.0 * tangent_at(path.at(400.0))), 40.0);
}

TEST(ProgressTarget, LoopsOnAClosedPathAndHoldsAtTheEndOfAnOpenOne)
{
  const Path open(fixtures::training_points(), false);
  ProgressTarget end(open, {0.5, 40.0}, open.length() - 1.0);
  const PathPoint last = open.at(open.length());
  const VtpState held = end.advance(1.0, position_of(last) + 50.0 * tangent_at(last), 20.0 * tangent_at(last));
  EXPECT_TRUE(held.end_reached);
  EXPECT_DOUBLE_EQ(held.point.s, open.length());

  const Path closed(fixtures::training_points(), true);
  ProgressTarget loop(closed, {0.5, 40.0}, closed.length() - 1.0);
  const PathPoint p = loop.current().point;
  const VtpState next = loop.advance(0.5, position_of(p) + 5.0 * tangent_at(p), 10.0 * tangent_at(p));
  EXPECT_EQ(next.lap, 1);
  EXPECT_NEAR(next.point.s, 4.0, 1e-6);
}

TEST(ProgressTarget, BadParametersAndInputsAreRefusedOrIgnored)
{
  const Path path(fixtures::training_points(), false);
  EXPECT_THROW(ProgressTarget(path, {0.0, 40.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(ProgressTarget(path, {0.5, std::nan("")}, 0.0), std::invalid_argument);
  EXPECT_THROW(ProgressTarget(path, {0.5, 40.0}, -1.0), std::invalid_argument);
  ProgressTarget target(path, {0.5, 40.0}, 100.0);
  const PathPoint p = target.current().point;
  EXPECT_DOUBLE_EQ(target.advance(-0.1, position_of(p), 10.0 * tangent_at(p)).point.s, 100.0);
  EXPECT_DOUBLE_EQ(target.advance(0.1, {std::nan(""), 0.0}, 10.0 * tangent_at(p)).point.s, 100.0);
  EXPECT_DOUBLE_EQ(target.advance(0.1, position_of(p), {INFINITY, 0.0}).point.s, 100.0);
}
