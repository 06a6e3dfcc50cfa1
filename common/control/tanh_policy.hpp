// The constrained optimal policy in value-gradient form (docs/algorithm.md section 6, Lemma 1):
//   a = g_e' grad V,  lam_j by the sign of u_tilde_j = -sign(a_j),  u_tilde_j = -lam_j tanh(a_j / (2 lam_j r_j)).
// u = u_bar + u_tilde lies inside [u_min, u_max] by construction — no clipping. (In floating
// point tanh(D) rounds to exactly 1 for |D| > ~19, so the command then equals the bound to the
// last bit: inside the closed box, though no longer strictly.)
#pragma once

#include <Eigen/Core>

#include "control/feedforward.hpp"

namespace curvetrack::control {

struct PolicyCommand {
  Eigen::Vector2d u;        // total command (u_v, u_w)
  Eigen::Vector2d u_bar;    // feed-forward
  Eigen::Vector2d u_tilde;  // feedback part
  Eigen::Vector2d lambda;   // the bound used per input
};

// a = g_e(x_e)' grad V(x_e).
Eigen::Vector2d value_gradient_projection(const Eigen::Vector3d& e, const Eigen::Vector3d& grad_v);

// The policy for a given projection a (= g_e' grad V).
PolicyCommand tanh_policy(const Eigen::Vector2d& a, const Eigen::Vector2d& u_bar, const FeedbackBounds& bounds, const Eigen::Vector2d& r);

}  // namespace curvetrack::control
