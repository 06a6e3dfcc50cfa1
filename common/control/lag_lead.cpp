#include "control/lag_lead.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace curvetrack::control {

LedMotion lead_motion(const PlanarPose& pose, const Eigen::Vector2d& ground_velocity, double heading_rate,
                      double horizon)
{
  if (!std::isfinite(horizon) || horizon < 0.0)
    throw std::invalid_argument("lag lead: the horizon must be finite and >= 0 s");
  const double r = std::isfinite(heading_rate) ? heading_rate : 0.0;
  const Eigen::Vector2d v = ground_velocity.allFinite() ? ground_velocity : Eigen::Vector2d::Zero();
  LedMotion led;
  // The displacement turns by half the heading change: the chord of an arc at a constant rate.
  const Eigen::Vector2d displacement = Eigen::Rotation2Dd(0.5 * r * horizon) * (horizon * v);
  led.pose = {pose.x + displacement.x(), pose.y + displacement.y(), pose.psi + r * horizon};
  led.ground_velocity = Eigen::Rotation2Dd(r * horizon) * v;
  return led;
}

}  // namespace curvetrack::control
