#include "control/tanh_policy.hpp"

#include <cmath>

#include "control/frenet.hpp"

namespace curvetrack::control {

Eigen::Vector2d value_gradient_projection(const Eigen::Vector3d& e, const Eigen::Vector3d& grad_v)
{
  return error_input_matrix(e).transpose() * grad_v;
}

PolicyCommand tanh_policy(const Eigen::Vector2d& a, const Eigen::Vector2d& u_bar, const FeedbackBounds& bounds, const Eigen::Vector2d& r)
{
  PolicyCommand out;
  out.u_bar = u_bar;
  for (int j = 0; j < 2; ++j) {
    // a_j > 0 -> the feedback is negative -> the lower room applies (11).
    const bool negative = a[j] > 0.0;
    const double lam = negative ? bounds.below[j] : bounds.above[j];
    const double D = std::abs(a[j]) / (2.0 * lam * r[j]);
    out.lambda[j] = lam;
    out.u_tilde[j] = (negative ? -lam : lam) * std::tanh(D);
    // u measured from the bound it approaches: bound -/+ lam (1 - tanh D), with 1 - tanh D =
    // 2 / (1 + e^{2D}) computed without cancellation. u_bar + u_tilde would round one ulp past the
    // bound once tanh(D) == 1.0; this form cannot leave [u_min, u_max].
    const double room = lam * (2.0 / (1.0 + std::exp(2.0 * D)));
    out.u[j] = negative ? bounds.u_min[j] + room : bounds.u_max[j] - room;
  }
  return out;
}

}  // namespace curvetrack::control
