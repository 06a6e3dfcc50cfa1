#include "estimator/estimator_messages.hpp"

#include "time/time_point.hpp"

namespace curvetrack::estimator {

namespace msg = curvetrack_msgs::msg;

// The EKF's status is published as VehicleState.status: the same codes.
namespace StateStatus = msg::VehicleState_Constants;
static_assert(static_cast<std::uint8_t>(estimation::EstimateStatus::kOk) == StateStatus::STATUS_OK &&
              static_cast<std::uint8_t>(estimation::EstimateStatus::kDegraded) == StateStatus::STATUS_DEGRADED &&
              static_cast<std::uint8_t>(estimation::EstimateStatus::kInitializing) ==
                  StateStatus::STATUS_INITIALIZING &&
              static_cast<std::uint8_t>(estimation::EstimateStatus::kFailed) == StateStatus::STATUS_FAILED);

double stamp_seconds(const builtin_interfaces::msg::Time& t) { return time::to_seconds(time::from_idl(t)); }

estimation::GnssMeasurement from_msg(const msg::Gnss& m)
{
  estimation::GnssMeasurement g;
  g.stamp = stamp_seconds(m.header().stamp());
  g.fix = m.fix();
  g.x = m.x();
  g.y = m.y();
  g.vx = m.vx();
  g.vy = m.vy();
  g.position_std = m.position_std();
  g.velocity_std = m.velocity_std();
  return g;
}

estimation::ImuMeasurement from_msg(const msg::Imu& m)
{
  estimation::ImuMeasurement i;
  i.stamp = stamp_seconds(m.header().stamp());
  i.heading = m.heading();
  i.yaw_rate = m.yaw_rate();
  i.heading_std = m.heading_std();
  i.yaw_rate_std = m.yaw_rate_std();
  i.roll = m.roll();
  i.pitch = m.pitch();
  return i;
}

estimation::AirspeedMeasurement from_msg(const msg::Airspeed& m)
{
  estimation::AirspeedMeasurement a;
  a.stamp = stamp_seconds(m.header().stamp());
  a.airspeed = m.airspeed();
  a.airspeed_std = m.airspeed_std();
  return a;
}

msg::VehicleState state_msg(const StateData& s, std::int64_t stamp_ns)
{
  msg::VehicleState m;
  time::to_idl(stamp_ns, m.header().stamp());
  m.header().frame_id("enu");
  m.x(s.x);
  m.y(s.y);
  m.psi(s.psi);
  m.v(s.v);
  m.psi_rate(s.psi_rate);
  m.wind_x(s.wind_x);
  m.wind_y(s.wind_y);
  m.course(s.course);
  m.ground_speed(s.ground_speed);
  for (std::size_t i = 0; i < s.covariance.size(); ++i) m.covariance()[i] = s.covariance[i];
  m.status(static_cast<uint8_t>(s.status));
  return m;
}

}  // namespace curvetrack::estimator
