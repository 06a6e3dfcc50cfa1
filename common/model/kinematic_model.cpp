#include "model/kinematic_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace curvetrack::model {

void KinematicModelParams::validate() const
{
  if (substeps < 1) throw std::invalid_argument("kinematic model: substeps must be >= 1 (got " + std::to_string(substeps) + ")");
}

KinematicModel::KinematicModel(KinematicModelParams params) : params_(params) { params_.validate(); }

Eigen::Vector3d KinematicModel::derivative(const PlanarPose& p, double u_v, double u_w)
{
  return {u_v * std::cos(p.psi), u_v * std::sin(p.psi), u_w};
}

PlanarPose KinematicModel::step(const PlanarPose& p, double u_v, double u_w, double dt) const
{
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("kinematic model: dt must be finite and > 0");
  const double h = dt / params_.substeps;
  PlanarPose q = p;
  auto shifted = [](const PlanarPose& a, const Eigen::Vector3d& d, double s) {
    return PlanarPose{a.x + s * d.x(), a.y + s * d.y(), a.psi + s * d.z()};
  };
  for (int i = 0; i < params_.substeps; ++i) {
    const Eigen::Vector3d k1 = derivative(q, u_v, u_w);
    const Eigen::Vector3d k2 = derivative(shifted(q, k1, h / 2), u_v, u_w);
    const Eigen::Vector3d k3 = derivative(shifted(q, k2, h / 2), u_v, u_w);
    const Eigen::Vector3d k4 = derivative(shifted(q, k3, h), u_v, u_w);
    q = shifted(q, k1 + 2.0 * k2 + 2.0 * k3 + k4, h / 6.0);
  }
  return q;
}

}  // namespace curvetrack::model
