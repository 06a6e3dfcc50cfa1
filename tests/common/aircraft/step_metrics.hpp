// Rise and settling times of a sampled step response (shared by the autopilot tests).
#pragma once

#include <cmath>
#include <vector>

namespace curvetrack::aircraft::testing {

struct StepMetrics {
  double rise_time = NAN;      // 10% -> 90% of the step [s]
  double settling_time = NAN;  // last time outside +-band of the final value [s]
  double overshoot = 0.0;      // fraction of the step
};

// y sampled every dt from the step at t = 0, from y0 to target; band as a fraction of the step.
inline StepMetrics step_metrics(const std::vector<double>& y, double dt, double y0, double target, double band)
{
  StepMetrics m;
  const double step = target - y0;
  double t10 = NAN, t90 = NAN, peak = 0.0;
  double last_outside = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double f = (y[i] - y0) / step;
    const double t = i * dt;
    if (std::isnan(t10) && f >= 0.1) t10 = t;
    if (std::isnan(t90) && f >= 0.9) t90 = t;
    peak = std::max(peak, f);
    if (std::abs(f - 1.0) > band) last_outside = t + dt;
  }
  m.rise_time = t90 - t10;
  m.settling_time = last_outside;
  m.overshoot = std::max(0.0, peak - 1.0);
  return m;
}

}  // namespace curvetrack::aircraft::testing
