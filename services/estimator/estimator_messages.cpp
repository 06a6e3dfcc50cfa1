#include "estimator/estimator_messages.hpp"

#include "time/time_point.hpp"

namespace curvetrack::estimator {

namespace msg = curvetrack_msgs::msg;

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

}  // namespace curvetrack::estimator
