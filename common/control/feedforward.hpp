// Feed-forward (47) and the sign-dependent bounds of the feedback part (11) — docs/algorithm.md section 4.
#pragma once

#include <Eigen/Core>

#include "core/input_box.hpp"
#include "path/path.hpp"

namespace curvetrack::control {

// u_bar = (v_d, v_d kappa_d): the paper's feed-forward (47).
Eigen::Vector2d feedforward(double v_d, double kappa_d);

// How the controllers' common feed-forward is formed (docs/method.md, "Learning from flight").
enum class FeedforwardMode {
  kPaper,      // (v_d, v_d kappa): exact for the kinematic model (46) in still air
  kWindAware,  // the airspeed and heading rate that hold the VTP's ground track in the estimated wind
};
struct FeedforwardParams {
  FeedforwardMode mode = FeedforwardMode::kPaper;
  // Curvature taken this far ahead of the VTP (v_d * preview metres): the inner loops lag the
  // command, so the turn is commanded as it comes. 0 = at the VTP (the paper).
  double preview = 0.0;  // [s]
  // kWindAware keeps u_bar at least this far inside the box, so both feedback bounds stay > 0
  // (Assumption 1) when the wind asks for the box edge (a 3 m/s head wind at v_d 15 in 10..18).
  double speed_margin = 0.5;  // [m/s]
  double rate_margin = 0.05;  // [rad/s]
  void validate() const;      // throws std::invalid_argument naming the field
};
FeedforwardMode parse_feedforward_mode(
    const std::string& name);  // "paper" | "wind_aware"; throws std::invalid_argument
const char* to_string(FeedforwardMode mode);

// The feed-forward at the VTP for a path point `vtp` (and the path, for the preview):
//   paper:      (v_d, v_d kappa(s + v_d preview))
//   wind_aware: u_v = |v_d t - w|   (air speed whose sum with the wind w is v_d along the tangent t)
//               u_w = kappa(s + v_d preview) v_d^2 / (v_d - w.t)
//                       (the heading rate whose ground-track rate is kappa v_d: v_g chi' = v_a psi' cos(psi - chi)),
//               each held inside the box by its margin.
Eigen::Vector2d feedforward(const FeedforwardParams& params, const path::Path& path, const path::PathPoint& vtp,
                            double v_d, const Eigen::Vector2d& wind, const InputBox& box);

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
