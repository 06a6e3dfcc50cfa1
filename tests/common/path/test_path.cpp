#include <gtest/gtest.h>

#include <random>

#include "core/angles.hpp"
#include "path/path.hpp"
#include "path_fixtures.hpp"

using curvetrack::kPi;
using curvetrack::wrap_angle;
using curvetrack::path::Path;
using curvetrack::path::PathPoint;
namespace fixtures = curvetrack::path::testing;

namespace {

// Arc length by composite Simpson on |C'(u)| with many panels per span: an independent check
// of the Gauss-Legendre table (Simpson's error ~ h^4 is far below 1e-10 here).
double simpson_length(const Path& path, double u0, double u1, int panels)
{
  const auto& spline = path.spline();
  const double h = (u1 - u0) / panels;
  double sum = spline.speed(u0) + spline.speed(u1);
  for (int k = 1; k < panels; ++k) sum += (k % 2 ? 4.0 : 2.0) * spline.speed(u0 + k * h);
  return sum * h / 3.0;
}

double simpson_total(const Path& path)
{
  double total = 0.0;
  for (int i = 0; i < path.spline().span_count(); ++i) total += simpson_length(path, i, i + 1, 20000);
  return total;
}

}  // namespace

TEST(PathArcLength, StraightPathLengthIsExact)
{
  // Collinear control points at uneven spacing: the parametrisation is not uniform in speed,
  // but the length must be the distance between the end points.
  const Path path({{1, 2}, {4, 6}, {5.5, 8}, {10, 14}, {13, 18}, {31, 42}}, false);
  EXPECT_NEAR(path.length(), 50.0, 50.0 * 1e-13);
  for (double s = 0.0; s <= 50.0; s += 2.5) {
    const PathPoint p = path.at(s);
    EXPECT_NEAR(p.x, 1.0 + 0.6 * s, 1e-10) << s;
    EXPECT_NEAR(p.y, 2.0 + 0.8 * s, 1e-10) << s;
    EXPECT_NEAR(p.psi, std::atan2(0.8, 0.6), 1e-12);
    EXPECT_NEAR(p.kappa, 0.0, 1e-12);
    EXPECT_NEAR(p.dkappa_ds, 0.0, 1e-12);
  }
}

TEST(PathArcLength, MatchesIndependentQuadratureTo1e9)
{
  for (const bool closed : {false, true}) {
    for (const auto& points : {fixtures::wiggly_points(), fixtures::training_points()}) {
      const Path path(points, closed);
      const double reference = simpson_total(path);
      EXPECT_NEAR(path.length(), reference, 1e-10 * reference) << "closed " << closed;
      // Partial lengths too: arc_length_at_parameter at odd parameters.
      for (double u = 0.3; u < path.spline().parameter_end(); u += 0.77) {
        EXPECT_NEAR(path.arc_length_at_parameter(u), simpson_length(path, 0.0, u, 100000), 1e-9 * reference) << u;
      }
    }
  }
}

TEST(PathArcLength, InverseIsMonotoneAndConsistent)
{
  const Path path(fixtures::wiggly_points(), false);
  double previous_u = -1.0;
  for (double s = 0.0; s <= path.length(); s += path.length() / 997.0) {
    const double u = path.parameter_at(s);
    EXPECT_GT(u, previous_u) << s;
    previous_u = u;
    EXPECT_NEAR(path.arc_length_at_parameter(u), s, 1e-9) << s;
    // at(s) agrees with the spline at that parameter.
    const PathPoint p = path.at(s);
    const Eigen::Vector2d q = path.spline().position(u);
    EXPECT_NEAR(p.x, q.x(), 1e-9);
    EXPECT_NEAR(p.y, q.y(), 1e-9);
    EXPECT_DOUBLE_EQ(p.s, s);
  }
  EXPECT_NEAR(path.parameter_at(path.length()), path.spline().parameter_end(), 1e-12);
  EXPECT_NEAR(path.parameter_at(0.0), 0.0, 1e-15);
}

TEST(PathArcLength, PositionMovesOneMetrePerMetre)
{
  // |dC/ds| = 1: the chord over a short step is the step (to second order in curvature).
  const Path path(fixtures::wiggly_points(), true);
  const double h = 1e-3;
  for (double s = 1.0; s < path.length(); s += 7.3) {
    const PathPoint a = path.at(s - h);
    const PathPoint b = path.at(s + h);
    const PathPoint m = path.at(s);
    EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), 2 * h, 1e-8) << s;
    // and its direction is the heading
    EXPECT_NEAR(wrap_angle(std::atan2(b.y - a.y, b.x - a.x) - m.psi), 0.0, 1e-6) << s;
  }
}

TEST(PathCurvature, PeriodicSplineOnACircle)
{
  // A periodic cubic B-spline with N control points on a circle of radius R lies inside the control
  // polygon. At its knots C' = (P1 - P_-1)/2 and C'' = P_-1 - 2 P0 + P1, so exactly
  // kappa = 2 (1 - cos th) / (R sin^2 th), th = 2 pi / N; between knots kappa -> 1/R as N grows.
  const double radius = 250.0;
  for (const int n : {6, 12, 64}) {
    const Path path(fixtures::circle_points(n, radius, 100.0, -40.0), true);
    const double th = 2.0 * kPi / n;
    const double knot_kappa = 2.0 * (1.0 - std::cos(th)) / (radius * std::sin(th) * std::sin(th));
    for (int k = 0; k < n; ++k) {
      const PathPoint p = path.at_parameter(k);
      EXPECT_NEAR(p.kappa, knot_kappa, 1e-12 * knot_kappa) << "n " << n << " knot " << k;
    }
    // Mid-span radius (P0 + 23 P1 + 23 P2 + P3)/48 from the centre: (23 cos(th/2) + cos(3 th/2)) / 24.
    const double mid_radius = radius * (23.0 * std::cos(th / 2) + std::cos(1.5 * th)) / 24.0;
    const PathPoint mid = path.at_parameter(0.5);
    EXPECT_NEAR(std::hypot(mid.x - 100.0, mid.y + 40.0), mid_radius, 1e-9);
    for (double s = 0.0; s < path.length(); s += path.length() / 101.0) {
      const PathPoint p = path.at(s);
      EXPECT_GT(p.kappa, 0.0);  // counter-clockwise: turning left
      // The knot value is 1/R (1 + th^2/4 + O(th^4)): bound the deviation by th^2/2 relative.
      EXPECT_NEAR(p.kappa, 1.0 / radius, 0.5 * th * th / radius) << "n " << n << " s " << s;
    }
  }
  // Clockwise: negative curvature.
  auto points = fixtures::circle_points(32, radius);
  std::reverse(points.begin(), points.end());
  const Path clockwise(points, true);
  EXPECT_LT(clockwise.at(10.0).kappa, 0.0);
  const double th32 = 2.0 * kPi / 32;
  EXPECT_NEAR(clockwise.at(10.0).kappa, -1.0 / radius, 0.5 * th32 * th32 / radius);
}

TEST(PathCurvature, HeadingRateIsCurvatureAndDkappaMatchesFiniteDifferences)
{
  for (const bool closed : {false, true}) {
    const Path path(fixtures::wiggly_points(), closed);
    const double h = 1e-3;
    double max_dkappa = 0.0;
    for (double s = 0.5; s < path.length() - 0.5; s += 0.5) max_dkappa = std::max(max_dkappa, std::abs(path.at(s).dkappa_ds));
    ASSERT_GT(max_dkappa, 1e-5);  // the test path really has varying curvature
    int checked = 0;
    for (double s = 3.1; s < path.length() - 3.0; s += 4.7) {
      // dkappa/ds jumps at knots (C^2 spline): skip points whose difference stencil straddles one.
      const double u_minus = path.parameter_at(s - h), u_plus = path.parameter_at(s + h);
      if (std::floor(u_minus) != std::floor(u_plus)) continue;
      const PathPoint p = path.at(s);
      const PathPoint a = path.at(s - h);
      const PathPoint b = path.at(s + h);
      EXPECT_NEAR(wrap_angle(b.psi - a.psi) / (2 * h), p.kappa, 1e-7) << s;
      EXPECT_NEAR((b.kappa - a.kappa) / (2 * h), p.dkappa_ds, 1e-6 * max_dkappa) << s;
      ++checked;
    }
    EXPECT_GT(checked, 50);
  }
}

TEST(PathClosed, SeamIsContinuousInPositionHeadingAndCurvature)
{
  const Path path(fixtures::wiggly_points(), true);
  const double length = path.length();
  const PathPoint start = path.at(0.0);
  const PathPoint end = path.at(length - 1e-9);
  EXPECT_NEAR(start.x, end.x, 1e-8);
  EXPECT_NEAR(start.y, end.y, 1e-8);
  EXPECT_NEAR(wrap_angle(start.psi - end.psi), 0.0, 1e-8);
  EXPECT_NEAR(start.kappa, end.kappa, 1e-8);
  // Wrapping: s and s + k L give the same point, including negative s.
  for (const double s : {0.0, 12.5, 0.5 * length, length - 0.25}) {
    for (const int k : {-2, -1, 1, 3}) {
      const PathPoint a = path.at(s);
      const PathPoint b = path.at(s + k * length);
      EXPECT_NEAR(a.x, b.x, 1e-8);
      EXPECT_NEAR(a.y, b.y, 1e-8);
      EXPECT_NEAR(b.s, a.s, 1e-8 * length);
    }
  }
  EXPECT_LT(path.at(length).s, 1e-9);
  EXPECT_GE(path.at(-1e-12).s, 0.0);
  EXPECT_LT(path.at(-1e-12).s, length);
}

TEST(PathClosed, DropsTheClosingRepeatOfTheFirstWaypoint)
{
  auto points = fixtures::wiggly_points();
  const Path without(points, true);
  points.push_back(points.front());
  const Path with(points, true);
  EXPECT_EQ(with.control_points().size(), without.control_points().size());
  EXPECT_DOUBLE_EQ(with.length(), without.length());
}

TEST(PathOpen, ClampsArcLengthAndStartsAndEndsAtTheEndWaypoints)
{
  const auto points = fixtures::wiggly_points();
  const Path path(points, false);
  EXPECT_FALSE(path.closed());
  const PathPoint before = path.at(-50.0);
  const PathPoint after = path.at(path.length() + 50.0);
  EXPECT_DOUBLE_EQ(before.s, 0.0);
  EXPECT_DOUBLE_EQ(after.s, path.length());
  EXPECT_NEAR(before.x, points.front().x(), 1e-12);
  EXPECT_NEAR(before.y, points.front().y(), 1e-12);
  EXPECT_NEAR(after.x, points.back().x(), 1e-9);
  EXPECT_NEAR(after.y, points.back().y(), 1e-9);
  // Tangent at the start along the first leg of the control polygon.
  EXPECT_NEAR(before.psi, std::atan2(points[1].y() - points[0].y(), points[1].x() - points[0].x()), 1e-12);
}

TEST(PathHeading, IsWrappedIntoHalfOpenInterval)
{
  // Due west is +pi, never -pi.
  const Path west({{0, -0.0}, {-1, -0.0}, {-2, -0.0}, {-3, -0.0}}, false);
  EXPECT_EQ(west.at(1.0).psi, kPi);

  const Path path(fixtures::circle_points(16, 100.0), true);
  for (double s = 0.0; s < path.length(); s += 1.0) {
    const double psi = path.at(s).psi;
    EXPECT_GT(psi, -kPi);
    EXPECT_LE(psi, kPi);
  }
}

TEST(PathNearest, FindsTheFootOfTheNormal)
{
  const Path path(fixtures::training_points(), false);
  for (double s = 20.0; s < path.length() - 20.0; s += 53.0) {
    const PathPoint p = path.at(s);
    for (const double offset : {-40.0, -5.0, 0.0, 12.0, 60.0}) {  // R_min ~ 230 m
      const double x = p.x - offset * std::sin(p.psi);
      const double y = p.y + offset * std::cos(p.psi);
      EXPECT_NEAR(path.nearest(x, y), s, 1e-6) << "s " << s << " offset " << offset;
      EXPECT_NEAR(path.nearest(x, y, s + 15.0, 50.0), s, 1e-6) << "s " << s << " offset " << offset;
    }
  }
}

TEST(PathNearest, AgreesWithBruteForceOnRandomPoints)
{
  std::mt19937 rng(7);
  for (const bool closed : {false, true}) {
    const Path path(fixtures::wiggly_points(), closed);
    const auto dense = path.sample(0.05);
    std::uniform_real_distribution<double> x_dist(-100, 700), y_dist(-100, 450);
    for (int trial = 0; trial < 200; ++trial) {
      const double x = x_dist(rng), y = y_dist(rng);
      double brute = 1e300;
      for (const PathPoint& p : dense) brute = std::min(brute, std::hypot(p.x - x, p.y - y));
      const PathPoint found = path.at(path.nearest(x, y));
      const double distance = std::hypot(found.x - x, found.y - y);
      // Never worse than the dense samples, and better by at most the sampling error.
      EXPECT_LE(distance, brute + 1e-9) << x << " " << y;
      EXPECT_GE(distance, brute - 0.01) << x << " " << y;
    }
  }
}

TEST(PathNearest, HintedSearchWrapsTheSeamAndFallsBackWhenOutsideTheWindow)
{
  const Path path(fixtures::circle_points(24, 200.0), true);
  const double length = path.length();
  // A point just past the seam, with a hint just before it.
  const PathPoint target = path.at(3.0);
  // 15 m to the right of the path (outside the counter-clockwise circle), along the normal.
  const double x_out = target.x + 15.0 * std::sin(target.psi);
  const double y_out = target.y - 15.0 * std::cos(target.psi);
  const double s = path.nearest(x_out, y_out, length - 5.0, 30.0);
  EXPECT_NEAR(s, 3.0, 1e-6);
  // The point nearest to the start itself comes back as s in [0, length), not as length.
  const PathPoint start = path.at(0.0);
  for (const double d : {-1e-9, 0.0, 1e-9}) {
    const double s_start = path.nearest(start.x + d, start.y + 5.0 * d);
    EXPECT_GE(s_start, 0.0);
    EXPECT_LT(s_start, length);
    EXPECT_NEAR(std::remainder(s_start, length), 0.0, 1e-6);
  }
  // Hint on the far side of the circle: the window does not contain the nearest point -> global.
  const double far = path.nearest(x_out, y_out, 0.5 * length, 30.0);
  EXPECT_NEAR(far, 3.0, 1e-6);
  // Open path: a hint at the end clamps the window and finds the end itself.
  const Path open(fixtures::training_points(), false);
  EXPECT_NEAR(open.nearest(3000.0, 0.0, open.length() - 1.0, 50.0), open.length(), 1e-9);
  EXPECT_NEAR(open.nearest(-100.0, -100.0, 10.0, 50.0), 0.0, 1e-9);
}

TEST(PathSample, EqualSpacingWithTheEndOfOpenPaths)
{
  const Path open(fixtures::wiggly_points(), false);
  const auto points = open.sample(10.0);
  ASSERT_GE(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points.front().s, 0.0);
  EXPECT_DOUBLE_EQ(points.back().s, open.length());
  for (size_t i = 1; i + 1 < points.size(); ++i) EXPECT_NEAR(points[i].s - points[i - 1].s, 10.0, 1e-9);
  EXPECT_EQ(points.size(), static_cast<size_t>(std::ceil(open.length() / 10.0)) + 1);

  const Path closed(fixtures::wiggly_points(), true);
  const auto loop = closed.sample(10.0);
  EXPECT_EQ(loop.size(), static_cast<size_t>(std::ceil(closed.length() / 10.0)));
  EXPECT_LT(loop.back().s, closed.length());

  EXPECT_THROW(open.sample(0.0), std::invalid_argument);
  EXPECT_THROW(open.sample(-1.0), std::invalid_argument);
  EXPECT_THROW(open.sample(NAN), std::invalid_argument);
  EXPECT_THROW(open.sample(1e-9), std::invalid_argument);  // would be 1e12 points
}

TEST(PathRefusals, TooFewPoints)
{
  try {
    Path({{0, 0}, {1, 0}, {2, 1}}, false);
    FAIL() << "3 points accepted for an open path";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Path({{0, 0}, {1, 0}, {2, 1}, {3, 3}}, false));
  try {
    Path({{0, 0}, {1, 0}, {0, 0}}, true);  // two distinct points after dropping the closing repeat
    FAIL() << "2 distinct points accepted for a closed path";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 distinct"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Path({{0, 0}, {1, 0}, {0, 0}, {1, 0}}, true), std::invalid_argument);  // 2 distinct
  EXPECT_THROW(Path({}, false), std::invalid_argument);
  EXPECT_THROW(Path({}, true), std::invalid_argument);
  EXPECT_NO_THROW(Path({{0, 0}, {1, 0}, {0, 1}}, true));
}

TEST(PathRefusals, NonFiniteNumbers)
{
  for (const double bad : {NAN, INFINITY, -INFINITY}) {
    try {
      Path({{0, 0}, {1, bad}, {2, 1}, {3, 3}}, false);
      FAIL() << "non-finite accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("waypoint 1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    }
  }
  const Path path(fixtures::wiggly_points(), false);
  EXPECT_THROW(path.at(NAN), std::invalid_argument);
  EXPECT_THROW(path.at(INFINITY), std::invalid_argument);
  EXPECT_THROW(path.nearest(NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(path.nearest(0.0, 0.0, NAN, 10.0), std::invalid_argument);
  EXPECT_THROW(path.nearest(0.0, 0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(path.parameter_at(NAN), std::invalid_argument);
}

TEST(PathRefusals, RepeatedConsecutiveWaypoints)
{
  try {
    Path({{0, 0}, {1, 0}, {1, 0}, {2, 1}, {3, 3}}, false);
    FAIL() << "repeat accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints 1 and 2 are repeated"), std::string::npos) << e.what();
  }
  // Closer than the tolerance counts as repeated.
  EXPECT_THROW(Path({{0, 0}, {1, 0}, {1, 1e-8}, {2, 1}, {3, 3}}, false), std::invalid_argument);
  // Closed: the last may repeat the first, but nothing else may repeat.
  EXPECT_NO_THROW(Path({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}, true));
  EXPECT_THROW(Path({{0, 0}, {10, 0}, {10, 10}, {10, 10}, {0, 10}}, true), std::invalid_argument);
  EXPECT_THROW(Path({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}, {0, 0}}, true), std::invalid_argument);
  // An open path may start and end at the same place (not consecutive).
  EXPECT_NO_THROW(Path({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}, false));
}

TEST(PathRefusals, CuspsAreRefused)
{
  // Collinear closed path: the spline must turn back on itself, its tangent vanishes.
  try {
    Path({{0, 0}, {10, 0}, {20, 0}}, true);
    FAIL() << "cusp accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tangent vanishes"), std::string::npos) << e.what();
  }
  // A hairpin that comes straight back: C'(knot) = (P2 - P0)/2 = 0.
  EXPECT_THROW(Path({{0, 0}, {10, 0}, {20, 0}, {10, 0}, {0, 0}}, false), std::invalid_argument);
}

TEST(PathCopy, SharesTheImmutableGeometry)
{
  const Path a(fixtures::wiggly_points(), true);
  const Path b = a;
  EXPECT_DOUBLE_EQ(a.length(), b.length());
  EXPECT_EQ(a.control_points().data(), b.control_points().data());
}

TEST(PathArcLength, InverseOnTheHilPathAtRandomArcLengths)
{
  // Table 2 in ENU about WP 1 (rounded to 1 mm: the geometry test does not need the geodesy).
  const Path path({{0.0, 0.0}, {-332.473, 476.974}, {-517.209, -55.447}, {-258.617, -521.334}, {258.592, 410.418},
                   {424.847, 22.194}, {350.975, -366.039}, {0.0, 0.0}},
                  true);
  EXPECT_EQ(path.control_points().size(), 7u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> dist(0.0, path.length());
  for (int k = 0; k < 20000; ++k) {
    const double s = dist(rng);
    const double u = path.parameter_at(s);
    ASSERT_NEAR(path.arc_length_at_parameter(u), s, 1e-9) << s;
  }
}
