// The cost of docs/algorithm.md section 5: J = int E(x_e) + U(u_tilde) dt with E = x_e' Q x_e and the
// non-quadratic input cost (10) that makes the optimal policy a bounded tanh.
#pragma once

#include <Eigen/Core>
#include <string>

#include "control/feedforward.hpp"

namespace curvetrack::control {

struct CostWeights {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  // state weight (Table 1: I3)
  Eigen::Vector2d r = Eigen::Vector2d::Ones();      // diagonal of R (Table 1: I2)

  // Empty if valid (Q symmetric positive semi-definite and finite, r > 0), else why not.
  std::string validation_error() const;
};

// E(x_e) = x_e' Q x_e.
double state_cost(const Eigen::Vector3d& e, const Eigen::Matrix3d& Q);

// U_j for one input in closed form: lam^2 r [(1+z) ln(1+z) + (1-z) ln(1-z)], z = u/lam, which is
// 2 lam r u atanh(u/lam) + lam^2 r ln(1 - u^2/lam^2) rewritten to stay finite (2 lam^2 r ln 2) at
// |u| = lam. |u| > lam (a command outside the box) is clamped to the bound: the sim counts those.
double input_cost_1d(double u_tilde, double lam, double r);

// U(u_tilde) = sum_j U_j with lam_j picked by the sign of u_tilde_j.
double input_cost(const Eigen::Vector2d& u_tilde, const FeedbackBounds& bounds, const Eigen::Vector2d& r);

// Beyond the paper (controller `heading_rate_cost`, docs/method.md "The heading gap"): a running
// cost w (r - u_bar_w)^2 on the airframe's heading rate r as estimated, against the feed-forward's,
// added to E in the IRL integrand. It prices what the airframe turns, not what is commanded (behind
// the autopilot's lag the two differ), and vanishes on the path, where r = u_bar_w.
double heading_rate_cost(double heading_rate, double u_bar_w, double weight);

// The same integral 2 int_0^u lam r atanh(s/lam) ds by Gauss-Legendre quadrature (a check of
// the closed form; slow). Requires |u| < lam.
double input_cost_1d_quadrature(double u_tilde, double lam, double r, int panels = 64);

}  // namespace curvetrack::control
