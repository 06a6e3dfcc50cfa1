// Assumption 1 (docs/algorithm.md section 2): the feed-forward u_bar = (v_d, v_d kappa(s)) lies strictly
// inside the input box along the whole path, so both asymmetric bounds lam_j of section 4 are > 0:
//     v_min < v_d < v_max   and   |v_d kappa(s)| < w_max for every s.
#pragma once

#include <string>

#include "core/input_box.hpp"
#include "path/path.hpp"

namespace curvetrack::path {

// The largest |kappa| on the path and where it is.
struct CurvatureExtreme {
  double s = 0.0;      // [m]
  double kappa = 0.0;  // signed value there [1/m]
};

// Dense sampling of every knot span (curvature is smooth inside a span), then golden-section
// refinement around the largest sample of each span: accurate to ~1e-12 in the parameter.
CurvatureExtreme max_abs_curvature(const Path& path);

struct Feasibility {
  enum class Violation { kNone, kInvalidInput, kSpeedTooLow, kSpeedTooHigh, kTurnRate };

  bool feasible = false;
  Violation violation = Violation::kInvalidInput;
  std::string message;        // empty when feasible; else names the value, the bound and (turn rate) s
  double s = 0.0;             // where |v_d kappa| is largest [m]
  double max_turn_rate = 0.0; // max |v_d kappa| [rad/s]
  double turn_rate_margin = 0.0;  // w_max - max |v_d kappa| [rad/s]
  double speed_margin_low = 0.0;  // v_d - v_min [m/s]
  double speed_margin_high = 0.0; // v_max - v_d [m/s]
};

Feasibility check_feasibility(const Path& path, double v_d, const InputBox& box);

}  // namespace curvetrack::path
