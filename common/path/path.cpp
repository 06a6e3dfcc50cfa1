#include "path/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"

namespace curvetrack::path {
namespace {

// 8-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 15.
constexpr int kGaussPoints = 8;
constexpr double kGaussNodes[kGaussPoints] = {
    -0.9602898564975362316835609, -0.7966664774136267395915539, -0.5255324099163289858177390,
    -0.1834346424956498049394761, 0.1834346424956498049394761,  0.5255324099163289858177390,
    0.7966664774136267395915539,  0.9602898564975362316835609};
constexpr double kGaussWeights[kGaussPoints] = {
    0.1012285362903762591525314, 0.2223810344533744705443560, 0.3137066458778872873379622,
    0.3626837833783619829651504, 0.3626837833783619829651504, 0.3137066458778872873379622,
    0.2223810344533744705443560, 0.1012285362903762591525314};

constexpr int kInitialIntervalsPerSpan = 64;  // sets how good the Hermite guess of u(s) is: ~1e-5 m
constexpr int kMaxRefinementDepth = 20;
constexpr double kQuadratureRelTol = 1e-14;

double span_speed(const CubicBSpline::SpanPolynomial& c, double t)
{
  const double dx = c.x[1] + t * (2.0 * c.x[2] + t * 3.0 * c.x[3]);
  const double dy = c.y[1] + t * (2.0 * c.y[2] + t * 3.0 * c.y[3]);
  return std::sqrt(dx * dx + dy * dy);
}

double integrate_speed(const CubicBSpline::SpanPolynomial& c, double t0, double t1)
{
  const double half = 0.5 * (t1 - t0);
  const double mid = 0.5 * (t1 + t0);
  double sum = 0.0;
  for (int k = 0; k < kGaussPoints; ++k) sum += kGaussWeights[k] * span_speed(c, mid + half * kGaussNodes[k]);
  return half * sum;
}

// Geometry from the derivatives at one parameter value (analytic, see docs/algorithm.md section 2):
// kappa = (x'y'' - y'x'') / v^3, dkappa/ds = (N' v^2 - 3 N (C'.C'')) / v^6 with N = x'y'' - y'x''.
PathPoint point_from(const CubicBSpline::SpanPolynomial& c, double t, double s)
{
  const double x = c.x[0] + t * (c.x[1] + t * (c.x[2] + t * c.x[3]));
  const double y = c.y[0] + t * (c.y[1] + t * (c.y[2] + t * c.y[3]));
  const double dx = c.x[1] + t * (2.0 * c.x[2] + t * 3.0 * c.x[3]);
  const double dy = c.y[1] + t * (2.0 * c.y[2] + t * 3.0 * c.y[3]);
  const double ddx = 2.0 * c.x[2] + 6.0 * c.x[3] * t;
  const double ddy = 2.0 * c.y[2] + 6.0 * c.y[3] * t;
  const double dddx = 6.0 * c.x[3];
  const double dddy = 6.0 * c.y[3];
  const double v2 = dx * dx + dy * dy;
  const double v = std::sqrt(v2);
  const double cross = dx * ddy - dy * ddx;
  const double cross_rate = dx * dddy - dy * dddx;
  const double dot = dx * ddx + dy * ddy;
  PathPoint p;
  p.s = s;
  p.x = x;
  p.y = y;
  p.psi = std::atan2(dy, dx);          // in [-pi, pi]; -pi only for dy = -0
  if (p.psi <= -kPi) p.psi += 2.0 * kPi;  // (-pi, pi] as wrap_angle, without its remainder()
  p.kappa = cross / (v2 * v);
  p.dkappa_ds = (cross_rate * v2 - 3.0 * cross * dot) / (v2 * v2 * v2);
  return p;
}

std::string format_point(const Eigen::Vector2d& p)
{
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

}  // namespace

// One sub-interval of a knot span with its cumulative arc length at both ends.
struct Interval {
  double t0, t1;  // local span parameter
  double s0, s1;  // arc length at t0, t1
  double v0, v1;  // speed |C'| at t0, t1
  int span;
};

struct Path::Impl {
  bool closed = false;
  std::vector<Eigen::Vector2d> control_points;
  CubicBSpline spline;
  std::vector<Interval> intervals;
  std::vector<double> interval_start_s;     // intervals[i].s0, contiguous for the binary search
  std::vector<int> first_interval_of_span;  // size spans + 1
  double length = 0.0;

  double normalize(double s) const
  {
    if (closed) {
      double w = std::fmod(s, length);
      if (w < 0.0) w += length;
      if (w >= length) w = 0.0;  // -tiny + length rounds to length
      return w;
    }
    return s < 0.0 ? 0.0 : (s > length ? length : s);
  }

  const Interval& interval_at_s(double s) const
  {
    auto it = std::upper_bound(interval_start_s.begin(), interval_start_s.end(), s);
    size_t idx = it == interval_start_s.begin() ? 0 : static_cast<size_t>(it - interval_start_s.begin()) - 1;
    return intervals[idx];
  }

  // Cubic Hermite guess of t(s) on iv from the end values and slopes dt/ds = 1/v: error O(h^4).
  static double hermite_guess(const Interval& iv, double s)
  {
    const double h = iv.s1 - iv.s0;
    if (!(h > 0.0)) return iv.t0;
    const double tau = (s - iv.s0) / h;
    const double tau2 = tau * tau;
    const double tau3 = tau2 * tau;
    const double t = (2 * tau3 - 3 * tau2 + 1) * iv.t0 + (tau3 - 2 * tau2 + tau) * h / iv.v0 +
                     (-2 * tau3 + 3 * tau2) * iv.t1 + (tau3 - tau2) * h / iv.v1;
    return (t >= iv.t0 && t <= iv.t1) ? t : iv.t0 + tau * (iv.t1 - iv.t0);
  }

  // Spline parameter at s to ~1e-5 m: enough for search windows.
  double approximate_parameter(double s) const
  {
    const double sn = normalize(s);
    const Interval& iv = interval_at_s(sn);
    return iv.span + hermite_guess(iv, sn);
  }

  // Local parameter t on iv.span at arc length s in [iv.s0, iv.s1].
  double local_parameter(const Interval& iv, double s) const
  {
    if (!(iv.s1 - iv.s0 > 0.0)) return iv.t0;
    const CubicBSpline::SpanPolynomial& c = spline.span(iv.span);
    double t = hermite_guess(iv, s);  // in [t0, t1]
    double lo = iv.t0;
    double hi = iv.t1;
    const double tolerance = 1e-13 * std::max(1.0, iv.s1);
    // Safeguarded Newton on F(t) = s(t) - s, F' = |C'(t)| > 0; the bracket keeps it monotone.
    for (int iteration = 0; iteration < 40; ++iteration) {
      const double f = iv.s0 + integrate_speed(c, iv.t0, t) - s;
      if (std::abs(f) <= tolerance) break;
      if (f > 0.0) hi = t; else lo = t;
      const double dx = c.x[1] + t * (2.0 * c.x[2] + t * 3.0 * c.x[3]);
      const double dy = c.y[1] + t * (2.0 * c.y[2] + t * 3.0 * c.y[3]);
      const double v2 = dx * dx + dy * dy;
      const double v = std::sqrt(v2);
      const double next = t - f / v;
      if (!(next > lo && next < hi)) {
        t = 0.5 * (lo + hi);
        continue;
      }
      // After a Newton step the error is ~ F''/(2 F'^2) f^2 = (C'.C'')/(2 v^3) f^2 [m]: when that is far
      // below the tolerance, take the step without paying for another quadrature to confirm it.
      // (With 64 intervals per span the Hermite guess is within ~1e-5 m, so one step is the rule.)
      const double ddx = 2.0 * c.x[2] + 6.0 * c.x[3] * t;
      const double ddy = 2.0 * c.y[2] + 6.0 * c.y[3] * t;
      const double predicted_error = std::abs(dx * ddx + dy * ddy) / (2.0 * v2 * v) * f * f;
      t = next;
      if (predicted_error < 0.01 * tolerance) break;
    }
    return t;
  }

  double arc_length_at(int span, double t) const
  {
    const auto first = intervals.begin() + first_interval_of_span[static_cast<size_t>(span)];
    const auto last = intervals.begin() + first_interval_of_span[static_cast<size_t>(span) + 1];
    auto it = std::upper_bound(first, last, t, [](double value, const Interval& iv) { return value < iv.t0; });
    const Interval& iv = it == first ? *first : *(it - 1);
    return iv.s0 + integrate_speed(spline.span(span), iv.t0, t);
  }

  PathPoint at(double s) const
  {
    const double sn = normalize(s);
    const Interval& iv = interval_at_s(sn);
    return point_from(spline.span(iv.span), local_parameter(iv, sn), sn);
  }

  // Squared distance to (x, y) and its parameter derivatives, for the nearest-point search.
  struct DistanceTerms {
    double f;    // |C - q|^2 / 2
    double g;    // (C - q) . C'
    double gp;   // |C'|^2 + (C - q) . C''
  };
  DistanceTerms distance_terms(double u, const Eigen::Vector2d& q) const
  {
    const SplineDerivatives d = spline.evaluate(u);
    const Eigen::Vector2d r = d.p - q;
    return {0.5 * r.squaredNorm(), r.dot(d.d1), d.d1.squaredNorm() + r.dot(d.d2)};
  }

  // Local minimiser of |C(u) - q| in [a, b] (unwrapped u), by Newton on g = 0 kept in a bracket.
  double refine_nearest(double a, double b, double u, const Eigen::Vector2d& q) const
  {
    for (int iteration = 0; iteration < 60; ++iteration) {
      const DistanceTerms d = distance_terms(u, q);
      if (d.g > 0.0) b = u; else a = u;
      double next = (d.gp > 0.0) ? u - d.g / d.gp : 0.5 * (a + b);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (std::abs(next - u) <= 1e-14 * (1.0 + std::abs(u))) { u = next; break; }
      u = next;
    }
    return u;
  }

  // Best local minimum over samples of [u_lo, u_hi]; returns the unwrapped parameter.
  double nearest_in(double u_lo, double u_hi, int samples, const Eigen::Vector2d& q, bool cyclic) const
  {
    double best_u = u_lo;
    double best_f = std::numeric_limits<double>::infinity();
    const double step = (u_hi - u_lo) / samples;
    // Walk the samples keeping a three-point window; refine every local minimum.
    double f_prev2 = 0, f_prev = 0;
    auto f_at = [&](int k) {
      const Eigen::Vector2d r = spline.position(u_lo + k * step) - q;
      return 0.5 * r.squaredNorm();
    };
    auto consider = [&](int k) {
      // The bracket of a sample is its two neighbours (a cyclic search wraps across the seam).
      const double a = u_lo + (cyclic ? k - 1 : std::max(k - 1, 0)) * step;
      const double b = u_lo + (cyclic ? k + 1 : std::min(k + 1, samples)) * step;
      const double u = refine_nearest(a, b, u_lo + k * step, q);
      const double f = distance_terms(u, q).f;
      if (f < best_f) { best_f = f; best_u = u; }
    };
    const double f0 = f_at(0);
    if (samples < 2) { consider(0); return best_u; }
    double f1 = f_at(1);
    // cyclic: sample k = samples is the same point as k = 0
    if (cyclic) { f_prev2 = f_at(samples - 1); } else { f_prev2 = std::numeric_limits<double>::infinity(); }
    if (f0 <= f_prev2 && f0 <= f1) consider(0);
    f_prev2 = f0;
    f_prev = f1;
    for (int k = 1; k < samples; ++k) {
      const double f_next = (k + 1 == samples && cyclic) ? f0 : f_at(k + 1);
      if (f_prev <= f_prev2 && f_prev <= f_next) consider(k);
      f_prev2 = f_prev;
      f_prev = f_next;
    }
    if (!cyclic && f_prev <= f_prev2) consider(samples);
    return best_u;
  }
};

Path::Path(std::vector<Eigen::Vector2d> waypoints, bool closed)
{
  for (size_t i = 0; i < waypoints.size(); ++i) {
    if (!std::isfinite(waypoints[i].x()) || !std::isfinite(waypoints[i].y())) {
      throw std::invalid_argument("path waypoint " + std::to_string(i) + " has a non-finite coordinate " +
                                  format_point(waypoints[i]));
    }
  }
  auto same = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() < kRepeatTolerance; };
  if (closed && waypoints.size() >= 2 && same(waypoints.front(), waypoints.back())) waypoints.pop_back();

  if (!closed && waypoints.size() < 4) {
    throw std::invalid_argument("an open path needs at least 4 waypoints (cubic B-spline control points), got " +
                                std::to_string(waypoints.size()));
  }
  if (closed && waypoints.size() < 3) {
    throw std::invalid_argument("a closed path needs at least 3 distinct waypoints, got " +
                                std::to_string(waypoints.size()) + " (after dropping the closing repeat of the first)");
  }
  const size_t n = waypoints.size();
  const size_t pairs = closed ? n : n - 1;
  for (size_t i = 0; i < pairs; ++i) {
    const size_t j = (i + 1) % n;
    if (same(waypoints[i], waypoints[j])) {
      throw std::invalid_argument("path waypoints " + std::to_string(i) + " and " + std::to_string(j) +
                                  " are repeated (both at " + format_point(waypoints[i]) +
                                  "): remove the duplicate");
    }
  }
  if (closed) {
    size_t distinct = 0;
    for (size_t i = 0; i < n; ++i) {
      bool seen = false;
      for (size_t k = 0; k < i && !seen; ++k) seen = same(waypoints[k], waypoints[i]);
      if (!seen) ++distinct;
    }
    if (distinct < 3) {
      throw std::invalid_argument("a closed path needs at least 3 distinct waypoints, got " + std::to_string(distinct));
    }
  }

  auto impl = std::make_shared<Impl>();
  impl->closed = closed;
  impl->control_points = waypoints;
  impl->spline = closed ? CubicBSpline::periodic(waypoints) : CubicBSpline::clamped(waypoints);
  const CubicBSpline& spline = impl->spline;
  const int spans = spline.span_count();

  // Arc-length table: every span split into equal intervals, each halved until the 8-point
  // Gauss-Legendre value agrees with the sum over its halves to kQuadratureRelTol.
  double s = 0.0;
  impl->first_interval_of_span.reserve(static_cast<size_t>(spans) + 1);
  for (int i = 0; i < spans; ++i) {
    impl->first_interval_of_span.push_back(static_cast<int>(impl->intervals.size()));
    const CubicBSpline::SpanPolynomial& c = spline.span(i);
    struct Pending { double t0, t1; int depth; };
    std::vector<Pending> stack;
    for (int k = kInitialIntervalsPerSpan - 1; k >= 0; --k) {
      stack.push_back({static_cast<double>(k) / kInitialIntervalsPerSpan,
                       k + 1 == kInitialIntervalsPerSpan ? 1.0 : static_cast<double>(k + 1) / kInitialIntervalsPerSpan,
                       0});
    }
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const double whole = integrate_speed(c, p.t0, p.t1);
      const double mid = 0.5 * (p.t0 + p.t1);
      const double halves = integrate_speed(c, p.t0, mid) + integrate_speed(c, mid, p.t1);
      if (std::abs(whole - halves) > kQuadratureRelTol * halves && p.depth < kMaxRefinementDepth) {
        stack.push_back({mid, p.t1, p.depth + 1});
        stack.push_back({p.t0, mid, p.depth + 1});
        continue;
      }
      Interval iv;
      iv.t0 = p.t0;
      iv.t1 = p.t1;
      iv.s0 = s;
      iv.s1 = s + halves;
      iv.v0 = span_speed(c, p.t0);
      iv.v1 = span_speed(c, p.t1);
      iv.span = i;
      s = iv.s1;
      impl->intervals.push_back(iv);
    }
  }
  impl->first_interval_of_span.push_back(static_cast<int>(impl->intervals.size()));
  impl->length = s;
  impl->interval_start_s.reserve(impl->intervals.size());
  for (const Interval& iv : impl->intervals) impl->interval_start_s.push_back(iv.s0);

  // Regularity: the tangent must not vanish anywhere (heading and curvature would be undefined).
  // The speed is smooth on each span: sample, then golden-section refine around the smallest sample.
  const double mean_speed = impl->length / spans;
  for (int i = 0; i < spans; ++i) {
    const CubicBSpline::SpanPolynomial& c = spline.span(i);
    constexpr int kSamples = 32;
    int best = 0;
    double best_speed = span_speed(c, 0.0);
    for (int k = 1; k <= kSamples; ++k) {
      const double v = span_speed(c, static_cast<double>(k) / kSamples);
      if (v < best_speed) { best_speed = v; best = k; }
    }
    double a = std::max(0, best - 1) / static_cast<double>(kSamples);
    double b = std::min(kSamples, best + 1) / static_cast<double>(kSamples);
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int iteration = 0; iteration < 100 && b - a > 1e-13; ++iteration) {
      const double m1 = b - ratio * (b - a);
      const double m2 = a + ratio * (b - a);
      if (span_speed(c, m1) < span_speed(c, m2)) b = m2; else a = m1;
    }
    const double t_min = 0.5 * (a + b);
    best_speed = std::min(best_speed, span_speed(c, t_min));
    if (!(best_speed > 1e-6 * mean_speed)) {
      std::ostringstream why;
      why << "path is not regular: its tangent vanishes (a cusp) near s = " << impl->arc_length_at(i, t_min)
          << " m, where the waypoints turn back on themselves; spread or reorder the waypoints";
      throw std::invalid_argument(why.str());
    }
  }
  impl_ = std::move(impl);
}

bool Path::closed() const { return impl_->closed; }
double Path::length() const { return impl_->length; }
const std::vector<Eigen::Vector2d>& Path::control_points() const { return impl_->control_points; }
const CubicBSpline& Path::spline() const { return impl_->spline; }

double Path::normalize(double s) const
{
  if (!std::isfinite(s)) throw std::invalid_argument("path arc length must be finite");
  return impl_->normalize(s);
}

PathPoint Path::at(double s) const
{
  if (!std::isfinite(s)) throw std::invalid_argument("Path::at: arc length must be finite");
  return impl_->at(s);
}

double Path::parameter_at(double s) const
{
  const double sn = normalize(s);
  const Interval& iv = impl_->interval_at_s(sn);
  return iv.span + impl_->local_parameter(iv, sn);
}

double Path::arc_length_at_parameter(double u) const
{
  if (!std::isfinite(u)) throw std::invalid_argument("path parameter must be finite");
  int span;
  double t;
  impl_->spline.locate(u, span, t);
  return impl_->arc_length_at(span, t);
}

PathPoint Path::at_parameter(double u) const
{
  if (!std::isfinite(u)) throw std::invalid_argument("path parameter must be finite");
  int span;
  double t;
  impl_->spline.locate(u, span, t);
  return point_from(impl_->spline.span(span), t, impl_->arc_length_at(span, t));
}

double Path::nearest(double x, double y) const
{
  if (!std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument("Path::nearest: point must be finite");
  const Impl& p = *impl_;
  constexpr int kSamplesPerSpan = 16;
  const double end = p.spline.parameter_end();
  const double u = p.nearest_in(0.0, end, kSamplesPerSpan * p.spline.span_count(), {x, y}, p.closed);
  return p.normalize(arc_length_at_parameter(u));  // u may lie just outside [0, end] on a closed path
}

double Path::nearest(double x, double y, double s_hint, double window) const
{
  if (!std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument("Path::nearest: point must be finite");
  if (!std::isfinite(s_hint)) throw std::invalid_argument("Path::nearest: s_hint must be finite");
  if (!(window > 0.0) || !std::isfinite(window)) throw std::invalid_argument("Path::nearest: window must be > 0 and finite");
  const Impl& p = *impl_;
  if (2.0 * window >= p.length) return nearest(x, y);
  double s_lo = s_hint - window;
  double s_hi = s_hint + window;
  bool lo_is_path_end = false;
  bool hi_is_path_end = false;
  if (!p.closed) {
    s_hint = p.normalize(s_hint);
    s_lo = std::max(0.0, s_hint - window);
    s_hi = std::min(p.length, s_hint + window);
    lo_is_path_end = s_lo <= 0.0;
    hi_is_path_end = s_hi >= p.length;
  }
  const double u_lo = p.approximate_parameter(s_lo);
  double u_hi = p.approximate_parameter(s_hi);
  if (p.closed && u_hi <= u_lo) u_hi += p.spline.parameter_end();  // window across the seam: unwrap
  const int samples = std::max(8, static_cast<int>(std::ceil((u_hi - u_lo) * 16.0)));
  const double u = p.nearest_in(u_lo, u_hi, samples, {x, y}, false);
  // At an edge of the window that is not an end of the path, the distance was still falling:
  // the vehicle is nearer another part of the path than the hinted one, so search everywhere.
  const double edge = 1e-9 * (u_hi - u_lo);
  if ((u - u_lo <= edge && !lo_is_path_end) || (u_hi - u <= edge && !hi_is_path_end)) return nearest(x, y);
  return p.normalize(arc_length_at_parameter(u));
}

std::vector<PathPoint> Path::sample(double ds) const
{
  if (!(ds > 0.0) || !std::isfinite(ds)) throw std::invalid_argument("Path::sample: ds must be > 0 and finite");
  const double length = impl_->length;
  constexpr double kMaxSamples = 1e7;
  if (length / ds > kMaxSamples) {
    throw std::invalid_argument("Path::sample: ds = " + std::to_string(ds) + " m gives more than 1e7 points on a " +
                                std::to_string(length) + " m path");
  }
  std::vector<PathPoint> points;
  const size_t count = static_cast<size_t>(std::floor(length / ds));
  points.reserve(count + 2);
  for (size_t k = 0; k <= count; ++k) {
    const double s = static_cast<double>(k) * ds;
    if (impl_->closed && s >= length - 1e-9 * ds) break;  // s = length is s = 0 again
    if (!impl_->closed && s > length) break;
    points.push_back(impl_->at(s));
  }
  if (!impl_->closed) {
    if (!points.empty() && points.back().s > length - 1e-9 * ds) points.pop_back();  // replaced by the exact end
    points.push_back(impl_->at(length));
  }
  return points;
}

}  // namespace curvetrack::path
