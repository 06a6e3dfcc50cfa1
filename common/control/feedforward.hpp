// Feed-forward (47) and the sign-dependent bounds of the feedback part (11) — docs/algorithm.md section 4.
#pragma once

#include <Eigen/Core>

#include "core/input_box.hpp"

namespace curvetrack::control {

// u_bar = (v_d, v_d kappa_d).
Eigen::Vector2d feedforward(double v_d, double kappa_d);

// The room the feedback part u_tilde has on each side of u_bar, per input j:
// below = u_bar_j - u_min_j (used when u_tilde_j < 0), above = u_max_j - u_bar_j (u_tilde_j >= 0).
struct FeedbackBounds {
  Eigen::Vector2d below;
  Eigen::Vector2d above;
  Eigen::Vector2d u_min;  // the box itself, so a command can be placed from its bound exactly
  Eigen::Vector2d u_max;

  // lam_j for a feedback of the given sign (11).
  double for_sign(int j, double u_tilde_j) const { return u_tilde_j < 0.0 ? below[j] : above[j]; }
  // Both sides strictly positive: Assumption 1 holds at this point.
  bool feasible() const { return (below.array() > 0.0).all() && (above.array() > 0.0).all(); }
};

FeedbackBounds feedback_bounds(const Eigen::Vector2d& u_bar, const InputBox& box);

}  // namespace curvetrack::control
