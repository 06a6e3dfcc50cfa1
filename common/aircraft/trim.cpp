#include "aircraft/trim.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace curvetrack::aircraft {

namespace {

RigidBodyState level_state(double airspeed, double alpha)
{
  RigidBodyState s;
  s.velocity_body << airspeed * std::cos(alpha), 0.0, airspeed * std::sin(alpha);
  s.set_euler(0.0, alpha, 0.0);
  return s;
}

Eigen::Vector3d residual(const FixedWingDynamics& model, double airspeed, const Eigen::Vector3d& z)
{
  const RigidBodyState s = level_state(airspeed, z(0));
  ControlSurfaces u;
  u.elevator = z(1);
  u.throttle = z(2);
  const auto d = model.derivatives(FixedWingDynamics::pack(s), u, Eigen::Vector3d::Zero());
  return {d(3), d(5), d(11)};
}

}  // namespace

TrimResult trim_level_flight(const FixedWingDynamics& model, double airspeed)
{
  TrimResult out;
  out.airspeed = airspeed;
  if (!(std::isfinite(airspeed) && airspeed > 0.0)) {
    out.why_infeasible = "airspeed must be finite and > 0";
    return out;
  }
  Eigen::Vector3d z(0.05, 0.0, 0.5);  // alpha, elevator, throttle
  for (int it = 0; it < 50; ++it) {
    out.iterations = it + 1;
    const Eigen::Vector3d r = residual(model, airspeed, z);
    out.residual = r.norm();
    if (out.residual < 1e-10) break;
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dz = Eigen::Vector3d::Zero();
      dz(j) = 1e-7;
      J.col(j) = (residual(model, airspeed, z + dz) - residual(model, airspeed, z - dz)) / 2e-7;
    }
    Eigen::Vector3d step = J.colPivHouseholderQr().solve(-r);
    if (!step.allFinite()) break;
    // Damp large alpha jumps: the lift curve is non-linear past stall.
    const double scale = std::min(1.0, 0.1 / std::max(1e-12, std::abs(step(0))));
    z += scale * step;
  }
  out.converged = out.residual < 1e-8;
  out.alpha = z(0);
  out.surfaces.elevator = z(1);
  out.surfaces.throttle = z(2);
  out.state = level_state(airspeed, z(0));
  const auto& p = model.params();
  std::ostringstream why;
  if (!out.converged) why << "Newton did not converge (residual " << out.residual << ")";
  else if (z(2) < 0.0 || z(2) > 1.0) why << "trim throttle " << z(2) << " outside [0, 1]";
  else if (std::abs(z(1)) > p.elevator_limit) why << "trim elevator " << z(1) << " rad beyond the limit";
  else if (z(0) > p.alpha0 - 0.05) why << "trim alpha " << z(0) << " rad within 0.05 rad of stall (alpha0)";
  out.why_infeasible = why.str();
  out.feasible = out.why_infeasible.empty();
  return out;
}

}  // namespace curvetrack::aircraft
