// Angle helpers used by the path, control and vehicle code.
#pragma once

#include <cmath>

namespace curvetrack {

constexpr double kPi = 3.14159265358979323846;

// Wrap an angle to (-pi, pi]: the convention of psi_e in docs/algorithm.md section 3.
inline double wrap_angle(double a)
{
  double w = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

}  // namespace curvetrack
