#include "path/bspline.hpp"

#include <stdexcept>

namespace curvetrack::path {
namespace {

using Poly = std::array<double, 4>;  // coefficients of 1, t, t^2, t^3

// p * (a + b t), dropping nothing: callers only multiply polynomials of degree <= 2.
Poly times_linear(const Poly& p, double a, double b)
{
  Poly out{};
  for (int m = 0; m < 4; ++m) {
    out[m] = a * p[m] + (m > 0 ? b * p[m - 1] : 0.0);
  }
  return out;
}

Poly add(const Poly& p, const Poly& q) { return {p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3] + q[3]}; }

}  // namespace

CubicBSpline CubicBSpline::clamped(const std::vector<Eigen::Vector2d>& control_points)
{
  const int n = static_cast<int>(control_points.size());
  if (n < 4) throw std::invalid_argument("a clamped cubic B-spline needs at least 4 control points");
  const int spans = n - 3;
  // Open-uniform knots: U[k] = clamp(k - 3, 0, spans), k = 0 .. n + 3.
  auto knot = [spans](int k) { return static_cast<double>(k < 3 ? 0 : (k - 3 > spans ? spans : k - 3)); };

  CubicBSpline spline;
  spline.periodic_ = false;
  spline.spans_.resize(static_cast<size_t>(spans));
  for (int i = 0; i < spans; ++i) {
    // Cox-de Boor recursion carried out on polynomials in t = u - i, on knot span k = i + 3
    // (U[k] = i, U[k+1] = i + 1): exact power-basis coefficients of the four non-zero basis functions.
    const int k = i + 3;
    std::array<Poly, 4> basis{};  // basis[r] = N_{k-3+r, d}
    basis[3] = {1.0, 0.0, 0.0, 0.0};
    for (int d = 1; d <= 3; ++d) {
      std::array<Poly, 4> next{};
      for (int j = k - d; j <= k; ++j) {
        const int r = j - (k - 3);
        Poly value{};
        if (j >= k - d + 1) {  // N_{j,d-1} is non-zero on this span
          const double denom = knot(j + d) - knot(j);
          // (u - U_j) / denom = (t + i - U_j) / denom
          value = add(value, times_linear(basis[r], (i - knot(j)) / denom, 1.0 / denom));
        }
        if (j + 1 <= k) {  // N_{j+1,d-1} is non-zero on this span
          const double denom = knot(j + d + 1) - knot(j + 1);
          // (U_{j+d+1} - u) / denom = (U_{j+d+1} - i - t) / denom
          value = add(value, times_linear(basis[r + 1], (knot(j + d + 1) - i) / denom, -1.0 / denom));
        }
        next[r] = value;
      }
      basis = next;
    }
    SpanPolynomial& c = spline.spans_[static_cast<size_t>(i)];
    c.x = {};
    c.y = {};
    for (int r = 0; r < 4; ++r) {
      const Eigen::Vector2d& p = control_points[static_cast<size_t>(k - 3 + r)];
      for (int m = 0; m < 4; ++m) {
        c.x[m] += basis[r][m] * p.x();
        c.y[m] += basis[r][m] * p.y();
      }
    }
  }
  return spline;
}

CubicBSpline CubicBSpline::periodic(const std::vector<Eigen::Vector2d>& control_points)
{
  const int m = static_cast<int>(control_points.size());
  if (m < 3) throw std::invalid_argument("a periodic cubic B-spline needs at least 3 control points");
  CubicBSpline spline;
  spline.periodic_ = true;
  spline.spans_.resize(static_cast<size_t>(m));
  auto point = [&](int j) -> const Eigen::Vector2d& { return control_points[static_cast<size_t>(((j % m) + m) % m)]; };
  for (int i = 0; i < m; ++i) {
    // The uniform cubic B-spline basis matrix, control points P0..P3 = i-1 .. i+2.
    const Eigen::Vector2d& p0 = point(i - 1);
    const Eigen::Vector2d& p1 = point(i);
    const Eigen::Vector2d& p2 = point(i + 1);
    const Eigen::Vector2d& p3 = point(i + 2);
    const Eigen::Vector2d c0 = (p0 + 4.0 * p1 + p2) / 6.0;
    const Eigen::Vector2d c1 = (p2 - p0) / 2.0;
    const Eigen::Vector2d c2 = (p0 - 2.0 * p1 + p2) / 2.0;
    const Eigen::Vector2d c3 = (-p0 + 3.0 * p1 - 3.0 * p2 + p3) / 6.0;
    SpanPolynomial& c = spline.spans_[static_cast<size_t>(i)];
    c.x = {c0.x(), c1.x(), c2.x(), c3.x()};
    c.y = {c0.y(), c1.y(), c2.y(), c3.y()};
  }
  return spline;
}

}  // namespace curvetrack::path
