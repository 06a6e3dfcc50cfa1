#include "estimation/vehicle_state_message.hpp"

#include <stdexcept>
#include <string>

#include "time/time_point.hpp"

namespace curvetrack::estimation {

namespace msg = curvetrack_msgs::msg;

// The EKF's status is published as VehicleState.status: the same codes.
namespace StateStatus = msg::VehicleState_Constants;
static_assert(static_cast<std::uint8_t>(EstimateStatus::kOk) == StateStatus::STATUS_OK &&
              static_cast<std::uint8_t>(EstimateStatus::kDegraded) == StateStatus::STATUS_DEGRADED &&
              static_cast<std::uint8_t>(EstimateStatus::kInitializing) == StateStatus::STATUS_INITIALIZING &&
              static_cast<std::uint8_t>(EstimateStatus::kFailed) == StateStatus::STATUS_FAILED);

msg::VehicleState to_msg(const VehicleEstimate& e)
{
  msg::VehicleState m;
  time::to_idl(e.stamp_ns, m.header().stamp());
  m.header().frame_id("enu");
  m.x(e.pose.x);
  m.y(e.pose.y);
  m.psi(e.pose.psi);
  m.v(e.v);
  m.psi_rate(e.psi_rate);
  m.wind_x(e.wind.x());
  m.wind_y(e.wind.y());
  m.course(e.course);
  m.ground_speed(e.ground_speed);
  for (std::size_t i = 0; i < e.covariance.size(); ++i) m.covariance()[i] = e.covariance[i];
  m.status(static_cast<std::uint8_t>(e.status));
  return m;
}

VehicleEstimate from_msg(const msg::VehicleState& m)
{
  if (m.status() > StateStatus::STATUS_FAILED)
    throw std::out_of_range("VehicleState.status " + std::to_string(m.status()) + " is no EstimateStatus");
  VehicleEstimate e;
  e.stamp_ns = time::from_idl(m.header().stamp());
  e.pose = PlanarPose{m.x(), m.y(), m.psi()};
  e.v = m.v();
  e.psi_rate = m.psi_rate();
  e.wind = Eigen::Vector2d(m.wind_x(), m.wind_y());
  e.course = m.course();
  e.ground_speed = m.ground_speed();
  for (std::size_t i = 0; i < e.covariance.size(); ++i) e.covariance[i] = m.covariance()[i];
  e.status = static_cast<EstimateStatus>(m.status());
  return e;
}

}  // namespace curvetrack::estimation
