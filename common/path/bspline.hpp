// Cubic B-splines in the plane with a uniform parameter: one unit of the parameter u per knot span.
// Each span is stored as its exact cubic polynomial (power basis), so evaluating the position and its
// first three derivatives is a few Horner steps, with no knot search and no allocation.
//
// * clamped: open-uniform knot vector [0,0,0,0,1,2,...,K,K,K,K] (K = n - 3 spans); the curve starts at
//   the first control point and ends at the last, tangent to the control polygon there.
// * periodic: uniform knots, m control points give m spans, C^2 everywhere including the seam.
//   Span i uses control points i-1, i, i+1, i+2 (mod m), so u = i lies next to control point i and the
//   curve starts (u = 0) near the first waypoint.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace curvetrack::path {

// Position and derivatives with respect to the spline parameter u.
struct SplineDerivatives {
  Eigen::Vector2d p;   // C(u)
  Eigen::Vector2d d1;  // C'(u)
  Eigen::Vector2d d2;  // C''(u)
  Eigen::Vector2d d3;  // C'''(u) (piecewise constant; right-sided at interior knots)
};

class CubicBSpline {
 public:
  // On span i, with t = u - i in [0, 1]: C = c[0] + c[1] t + c[2] t^2 + c[3] t^3, per coordinate.
  struct SpanPolynomial {
    std::array<double, 4> x;
    std::array<double, 4> y;
  };

  // Both need at least 4 (clamped) or 3 (periodic) control points; Path checks the input before.
  static CubicBSpline clamped(const std::vector<Eigen::Vector2d>& control_points);
  static CubicBSpline periodic(const std::vector<Eigen::Vector2d>& control_points);

  bool is_periodic() const { return periodic_; }
  int span_count() const { return static_cast<int>(spans_.size()); }
  // The parameter runs over [0, parameter_end()].
  double parameter_end() const { return static_cast<double>(spans_.size()); }
  const SpanPolynomial& span(int i) const { return spans_[static_cast<size_t>(i)]; }

  // Span index and local t for u: periodic splines wrap u, clamped ones clamp it to [0, end].
  // At an interior knot the span to the right is chosen (t = 0); at the end, the last span (t = 1).
  void locate(double u, int& span_index, double& t) const
  {
    const double end = parameter_end();
    if (periodic_) {
      u = std::fmod(u, end);
      if (u < 0.0) u += end;
    } else {
      u = u < 0.0 ? 0.0 : (u > end ? end : u);
    }
    int i = static_cast<int>(u);
    if (i >= span_count()) i = span_count() - 1;
    span_index = i;
    t = u - i;
  }

  Eigen::Vector2d position(double u) const
  {
    int i;
    double t;
    locate(u, i, t);
    const SpanPolynomial& c = spans_[static_cast<size_t>(i)];
    return {horner(c.x, t), horner(c.y, t)};
  }

  // |C'(u)|: the integrand of the arc length.
  double speed(double u) const
  {
    int i;
    double t;
    locate(u, i, t);
    const SpanPolynomial& c = spans_[static_cast<size_t>(i)];
    return std::hypot(horner_d1(c.x, t), horner_d1(c.y, t));
  }

  SplineDerivatives evaluate(double u) const
  {
    int i;
    double t;
    locate(u, i, t);
    const SpanPolynomial& c = spans_[static_cast<size_t>(i)];
    SplineDerivatives d;
    d.p = {horner(c.x, t), horner(c.y, t)};
    d.d1 = {horner_d1(c.x, t), horner_d1(c.y, t)};
    d.d2 = {2.0 * c.x[2] + 6.0 * c.x[3] * t, 2.0 * c.y[2] + 6.0 * c.y[3] * t};
    d.d3 = {6.0 * c.x[3], 6.0 * c.y[3]};
    return d;
  }

 private:
  static double horner(const std::array<double, 4>& c, double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }
  static double horner_d1(const std::array<double, 4>& c, double t) { return c[1] + t * (2.0 * c[2] + t * 3.0 * c[3]); }

  std::vector<SpanPolynomial> spans_;
  bool periodic_ = false;
};

}  // namespace curvetrack::path
