#include "control/frenet.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace curvetrack::control {

Eigen::Vector3d frenet_error(const PlanarPose& vehicle, const path::PathPoint& vtp)
{
  const double c = std::cos(vtp.psi), s = std::sin(vtp.psi);
  const double dx = vehicle.x - vtp.x, dy = vehicle.y - vtp.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(vehicle.psi - vtp.psi)};
}

PlanarPose pose_from_error(const Eigen::Vector3d& e, const path::PathPoint& vtp)
{
  const double c = std::cos(vtp.psi), s = std::sin(vtp.psi);
  return {vtp.x + c * e.x() - s * e.y(), vtp.y + s * e.x() + c * e.y(), wrap_angle(vtp.psi + e.z())};
}

Eigen::Vector3d error_drift(const Eigen::Vector3d& e, double v_d, double kappa_d)
{
  const double w_d = v_d * kappa_d;
  return {w_d * e.y() - v_d, -w_d * e.x(), -w_d};
}

Eigen::Matrix<double, 3, 2> error_input_matrix(const Eigen::Vector3d& e)
{
  Eigen::Matrix<double, 3, 2> g;
  g << std::cos(e.z()), 0.0, std::sin(e.z()), 0.0, 0.0, 1.0;
  return g;
}

Eigen::Vector3d error_rate(const Eigen::Vector3d& e, double v_d, double kappa_d, const Eigen::Vector2d& u)
{
  return error_drift(e, v_d, kappa_d) + error_input_matrix(e) * u;
}

}  // namespace curvetrack::control
