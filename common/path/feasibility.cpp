#include "path/feasibility.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace curvetrack::path {
namespace {

double abs_curvature(const CubicBSpline::SpanPolynomial& c, double t)
{
  const double dx = c.x[1] + t * (2.0 * c.x[2] + t * 3.0 * c.x[3]);
  const double dy = c.y[1] + t * (2.0 * c.y[2] + t * 3.0 * c.y[3]);
  const double ddx = 2.0 * c.x[2] + 6.0 * c.x[3] * t;
  const double ddy = 2.0 * c.y[2] + 6.0 * c.y[3] * t;
  const double v2 = dx * dx + dy * dy;
  return std::abs(dx * ddy - dy * ddx) / (v2 * std::sqrt(v2));
}

// A value as a person writes it: 19, 0.6, 15.25 (at most 4 decimals, trailing zeros dropped).
std::string plain(double v)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(4) << v;
  std::string text = out.str();
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

}  // namespace

CurvatureExtreme max_abs_curvature(const Path& path)
{
  const CubicBSpline& spline = path.spline();
  constexpr int kSamplesPerSpan = 128;
  double best_u = 0.0;
  double best_value = -1.0;
  for (int i = 0; i < spline.span_count(); ++i) {
    const CubicBSpline::SpanPolynomial& c = spline.span(i);
    int best_k = 0;
    double best_sample = -1.0;
    for (int k = 0; k <= kSamplesPerSpan; ++k) {
      const double value = abs_curvature(c, static_cast<double>(k) / kSamplesPerSpan);
      if (value > best_sample) { best_sample = value; best_k = k; }
    }
    double a = std::max(0, best_k - 1) / static_cast<double>(kSamplesPerSpan);
    double b = std::min(kSamplesPerSpan, best_k + 1) / static_cast<double>(kSamplesPerSpan);
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double m1 = b - ratio * (b - a), m2 = a + ratio * (b - a);
    double f1 = abs_curvature(c, m1), f2 = abs_curvature(c, m2);
    for (int iteration = 0; iteration < 200 && b - a > 1e-13; ++iteration) {
      if (f1 > f2) { b = m2; m2 = m1; f2 = f1; m1 = b - ratio * (b - a); f1 = abs_curvature(c, m1); }
      else { a = m1; m1 = m2; f1 = f2; m2 = a + ratio * (b - a); f2 = abs_curvature(c, m2); }
    }
    double t = 0.5 * (a + b);
    double value = abs_curvature(c, t);
    if (best_sample > value) { t = static_cast<double>(best_k) / kSamplesPerSpan; value = best_sample; }
    if (value > best_value) { best_value = value; best_u = i + t; }
  }
  const PathPoint p = path.at_parameter(best_u);
  return {p.s, p.kappa};
}

Feasibility check_feasibility(const Path& path, double v_d, const InputBox& box)
{
  Feasibility result;
  std::ostringstream why;
  why << std::setprecision(4);
  const std::string box_error = box.validation_error();
  if (!box_error.empty()) {
    result.message = "invalid input box: " + box_error;
    return result;
  }
  if (!std::isfinite(v_d)) {
    result.message = "v_d must be finite";
    return result;
  }
  const CurvatureExtreme extreme = max_abs_curvature(path);
  result.s = extreme.s;
  result.max_turn_rate = std::abs(v_d * extreme.kappa);
  result.turn_rate_margin = box.w_max - result.max_turn_rate;
  result.speed_margin_low = v_d - box.v_min;
  result.speed_margin_high = box.v_max - v_d;
  if (!(v_d > box.v_min)) {
    result.violation = Feasibility::Violation::kSpeedTooLow;
    why << "path infeasible: v_d = " << plain(v_d) << " m/s is not above v_min = " << plain(box.v_min) << " m/s";
  } else if (!(v_d < box.v_max)) {
    result.violation = Feasibility::Violation::kSpeedTooHigh;
    why << "path infeasible: v_d = " << plain(v_d) << " m/s is not below v_max = " << plain(box.v_max) << " m/s";
  } else if (!(result.max_turn_rate < box.w_max)) {
    result.violation = Feasibility::Violation::kTurnRate;
    // Fixed decimals throughout: a default-float precision of 1 printed a 54.7 m radius as "5e+01 m".
    why << std::fixed << std::setprecision(1) << "path infeasible at s = " << extreme.s
        << " m: |v_d kappa| = " << std::setprecision(3) << result.max_turn_rate
        << " rad/s exceeds w_max = " << plain(box.w_max) << " rad/s (v_d = " << plain(v_d) << " m/s, turn radius "
        << std::setprecision(1) << 1.0 / std::abs(extreme.kappa) << " m)";
  } else {
    result.feasible = true;
    result.violation = Feasibility::Violation::kNone;
    return result;
  }
  result.message = why.str();
  return result;
}

}  // namespace curvetrack::path
