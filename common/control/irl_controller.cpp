#include "control/irl_controller.hpp"

#include <stdexcept>

namespace curvetrack::control {

void CriticPolicy::validate() const
{
  if (!basis) throw std::invalid_argument("policy: no critic basis");
  if (weights.size() != basis->size())
    throw std::invalid_argument("policy: basis " + basis->name() + " has " + std::to_string(basis->size()) + " terms but " +
                                std::to_string(weights.size()) + " weights were given");
  if (!weights.allFinite()) throw std::invalid_argument("policy: weights must be finite");
  if (const std::string why = cost.validation_error(); !why.empty()) throw std::invalid_argument("policy: " + why);
  if (const std::string why = box.validation_error(); !why.empty()) throw std::invalid_argument("policy: " + why);
}

PolicyCommand CriticPolicy::command(const Eigen::Vector3d& e, const Eigen::Vector2d& u_bar) const
{
  const Eigen::Vector2d a = value_gradient_projection(e, basis->value_gradient(e, weights));
  return tanh_policy(a, u_bar, feedback_bounds(u_bar, box), cost.r);
}

PolicyCommand CriticPolicy::command(const Eigen::Vector3d& e, double v_d, double kappa_d) const
{
  return command(e, feedforward(v_d, kappa_d));
}

IrlController::IrlController(CriticPolicy policy) : policy_(std::move(policy)) { policy_.validate(); }

ControlCommand IrlController::compute(const ControlContext& context)
{
  ControlCommand out;
  out.error = frenet_error(context.vehicle, context.vtp);
  const PolicyCommand p = policy_.command(out.error, context.u_bar);
  out.u_v = p.u[0];
  out.u_w = p.u[1];
  out.u_bar = p.u_bar;
  out.u_tilde = p.u_tilde;
  return out;
}

}  // namespace curvetrack::control
