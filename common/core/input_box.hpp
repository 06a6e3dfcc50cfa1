// The asymmetric input constraints of docs/algorithm.md section 1: v_min <= u_v <= v_max,
// -w_max <= u_w <= w_max.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace curvetrack {

struct InputBox {
  double v_min = 14.0;  // stall margin [m/s] (Table 1)
  double v_max = 24.0;  // [m/s]
  double w_max = 0.6;   // [rad/s]

  double u_min(int j) const { return j == 0 ? v_min : -w_max; }
  double u_max(int j) const { return j == 0 ? v_max : w_max; }

  bool contains(double u_v, double u_w) const
  {
    return u_v >= v_min && u_v <= v_max && u_w >= -w_max && u_w <= w_max;
  }

  // Empty if valid, else why not.
  std::string validation_error() const
  {
    std::ostringstream why;
    if (!std::isfinite(v_min) || !std::isfinite(v_max) || !std::isfinite(w_max))
      why << "input box has a non-finite bound";
    else if (!(v_min > 0.0)) why << "v_min must be > 0 (got " << v_min << ")";
    else if (!(v_max > v_min)) why << "v_max must be > v_min (got " << v_max << " <= " << v_min << ")";
    else if (!(w_max > 0.0)) why << "w_max must be > 0 (got " << w_max << ")";
    return why.str();
  }
};

}  // namespace curvetrack
