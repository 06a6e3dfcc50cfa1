// The sim's message conversions (pure functions: no DDS entity is created).
#include <gtest/gtest.h>

#include "path/path_message.hpp"
#include "sim/sim_messages.hpp"
#include "time/time_point.hpp"

using namespace curvetrack::sim;

TEST(SimMessages, TruthAndPerfectStateCarryTheTruthAndTheStamp)
{
  curvetrack::aircraft::TruthState t;
  t.x = 1.5;
  t.y = -2.0;
  t.psi = 0.25;
  t.airspeed = 19.0;
  t.vx = 3.0;
  t.vy = 4.0;
  t.yaw_rate = 0.1;
  t.clipped_commands = 3;
  const auto m = truth_msg(t, 1'020'000'000, 51, 2);
  EXPECT_EQ(curvetrack::time::from_idl(m.header().stamp()), 1'020'000'000);
  EXPECT_EQ(m.step(), 51u);
  EXPECT_EQ(m.episode(), 2u);
  EXPECT_EQ(m.x(), 1.5);
  EXPECT_EQ(m.clipped_commands(), 3u);
  EXPECT_FALSE(m.crashed());
  const auto crashed = truth_msg(t, 1'020'000'000, 51, 2, 100.0, true);
  EXPECT_TRUE(crashed.crashed());
  EXPECT_EQ(crashed.altitude_command(), 100.0);
  const auto s = perfect_state_msg(t, 1'020'000'000);
  EXPECT_EQ(s.v(), 19.0);
  EXPECT_EQ(s.psi_rate(), 0.1);
  EXPECT_DOUBLE_EQ(s.ground_speed(), 5.0);
  EXPECT_EQ(s.status(), curvetrack_msgs::msg::VehicleState_Constants::STATUS_OK);
}

TEST(SimMessages, SensorStampsRoundToTheNanosecond)
{
  curvetrack::aircraft::GnssSample g;
  g.stamp = 0.1 + 0.2;  // 0.30000000000000004
  EXPECT_EQ(curvetrack::time::from_idl(gnss_msg(g).header().stamp()), 300'000'000);
  EXPECT_EQ(seconds_to_stamp_ns(12.34), 12'340'000'000);
}

TEST(SimMessages, SimCommandFieldsMapOneToOne)
{
  curvetrack_msgs::msg::SimCommand m;
  m.kind(curvetrack_msgs::msg::SimCommand_Constants::KIND_RESET_FRENET);
  m.vehicle("/uav2");
  m.episode(9);
  m.s0(12.0);
  m.y_e(-3.0);
  m.gusts(curvetrack_msgs::msg::SimCommand_Constants::GUSTS_MODERATE);
  m.seed(77);
  const SimCommandData c = from_msg(m);
  EXPECT_EQ(c.kind, curvetrack_msgs::msg::SimCommand_Constants::KIND_RESET_FRENET);
  EXPECT_EQ(c.vehicle, "/uav2");
  EXPECT_EQ(c.episode, 9u);
  EXPECT_EQ(c.s0, 12.0);
  EXPECT_EQ(c.y_e, -3.0);
  EXPECT_EQ(c.gusts, curvetrack_msgs::msg::SimCommand_Constants::GUSTS_MODERATE);
  EXPECT_EQ(c.seed, 77u);
}

TEST(SimMessages, APathIsRebuiltFromItsControlPointsAndABadOneIsRefused)
{
  curvetrack_msgs::msg::Path m;
  m.closed(false);
  for (int i = 0; i < 5; ++i) {
    curvetrack_msgs::msg::Point2 p;
    p.x(100.0 * i);
    p.y(i % 2 == 0 ? 0.0 : 50.0);
    m.control_points().push_back(p);
  }
  const curvetrack::path::Path path = curvetrack::path::path_from_msg(m);
  EXPECT_FALSE(path.closed());
  ASSERT_EQ(path.control_points().size(), 5u);
  EXPECT_EQ(path.control_points()[3].x(), 300.0);
  EXPECT_EQ(path.control_points()[3].y(), 50.0);
  m.control_points().resize(3);  // an open cubic B-spline needs 4
  EXPECT_THROW(curvetrack::path::path_from_msg(m), std::invalid_argument);
}

TEST(SimMessages, ClockCarriesTheStepStamp)
{
  EXPECT_EQ(curvetrack::time::from_idl(clock_msg(1'020'000'000).clock()), 1'020'000'000);
}
