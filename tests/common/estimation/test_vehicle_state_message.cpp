// estimation/vehicle_state_message: a VehicleEstimate goes out as idl/VehicleState.idl and comes
// back field for field; a message no rule would pass (an invalid stamp, an unknown status) is
// refused, not converted.
#include <gtest/gtest.h>

#include <stdexcept>

#include "estimation/vehicle_state_message.hpp"

namespace {

using curvetrack::estimation::EstimateStatus;
using curvetrack::estimation::VehicleEstimate;

VehicleEstimate an_estimate()
{
  VehicleEstimate e;
  e.stamp_ns = 1'700'000'000'123'456'789;  // a system-time stamp: exact to the nanosecond
  e.pose = curvetrack::PlanarPose{12.5, -3.25, 0.75};
  e.v = 17.5;
  e.psi_rate = -0.125;
  e.wind = Eigen::Vector2d(2.0, -1.5);
  e.course = 0.5;
  e.ground_speed = 18.25;
  for (std::size_t i = 0; i < e.covariance.size(); ++i) e.covariance[i] = 0.01 * static_cast<double>(i);
  e.status = EstimateStatus::kDegraded;
  return e;
}

TEST(VehicleStateMessage, AnEstimateGoesOutAndComesBackFieldForField)
{
  const VehicleEstimate e = an_estimate();
  const curvetrack_msgs::msg::VehicleState m = curvetrack::estimation::to_msg(e);
  EXPECT_EQ(m.header().stamp().sec(), 1'700'000'000);
  EXPECT_EQ(m.header().stamp().nanosec(), 123'456'789u);
  EXPECT_EQ(m.header().frame_id(), "enu");
  EXPECT_EQ(m.x(), 12.5);
  EXPECT_EQ(m.psi(), 0.75);
  EXPECT_EQ(m.wind_y(), -1.5);
  EXPECT_EQ(m.status(), curvetrack_msgs::msg::VehicleState_Constants::STATUS_DEGRADED);
  const VehicleEstimate back = curvetrack::estimation::from_msg(m);
  EXPECT_EQ(back.stamp_ns, e.stamp_ns);
  EXPECT_EQ(back.pose.x, e.pose.x);
  EXPECT_EQ(back.pose.y, e.pose.y);
  EXPECT_EQ(back.pose.psi, e.pose.psi);
  EXPECT_EQ(back.v, e.v);
  EXPECT_EQ(back.psi_rate, e.psi_rate);
  EXPECT_EQ(back.wind, e.wind);
  EXPECT_EQ(back.course, e.course);
  EXPECT_EQ(back.ground_speed, e.ground_speed);
  EXPECT_EQ(back.covariance, e.covariance);
  EXPECT_EQ(back.status, e.status);
}

TEST(VehicleStateMessage, AnInvalidStampOrUnknownStatusIsRefused)
{
  curvetrack_msgs::msg::VehicleState bad_stamp = curvetrack::estimation::to_msg(an_estimate());
  bad_stamp.header().stamp().nanosec(2'000'000'000u);
  EXPECT_THROW(curvetrack::estimation::from_msg(bad_stamp), std::invalid_argument);
  curvetrack_msgs::msg::VehicleState bad_status = curvetrack::estimation::to_msg(an_estimate());
  bad_status.status(4);
  EXPECT_THROW(curvetrack::estimation::from_msg(bad_status), std::out_of_range);
}

}  // namespace
