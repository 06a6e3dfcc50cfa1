#include "control/feedforward.hpp"

namespace curvetrack::control {

Eigen::Vector2d feedforward(double v_d, double kappa_d) { return {v_d, v_d * kappa_d}; }

FeedbackBounds feedback_bounds(const Eigen::Vector2d& u_bar, const InputBox& box)
{
  FeedbackBounds b;
  for (int j = 0; j < 2; ++j) {
    b.below[j] = u_bar[j] - box.u_min(j);
    b.above[j] = box.u_max(j) - u_bar[j];
    b.u_min[j] = box.u_min(j);
    b.u_max[j] = box.u_max(j);
  }
  return b;
}

}  // namespace curvetrack::control
