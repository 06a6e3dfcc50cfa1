#include <gtest/gtest.h>

#include "path/bspline.hpp"
#include "path_fixtures.hpp"

using curvetrack::path::CubicBSpline;
using curvetrack::path::SplineDerivatives;
namespace fixtures = curvetrack::path::testing;

namespace {

std::vector<Eigen::Vector2d> ten_points()
{
  return {{0, 0}, {10, 3}, {17, 12}, {15, 25}, {24, 31}, {38, 29}, {41, 15}, {55, 11}, {63, 20}, {70, 35}};
}

}  // namespace

TEST(ClampedBSpline, InterpolatesEndsTangentToControlPolygon)
{
  const auto points = ten_points();
  const CubicBSpline spline = CubicBSpline::clamped(points);
  ASSERT_EQ(spline.span_count(), 7);
  EXPECT_FALSE(spline.is_periodic());
  const SplineDerivatives start = spline.evaluate(0.0);
  const SplineDerivatives end = spline.evaluate(spline.parameter_end());
  EXPECT_NEAR((start.p - points.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((end.p - points.back()).norm(), 0.0, 1e-12);
  // Clamped cubic with unit interior knot spacing: C'(0) = 3 (P1 - P0) / (U4 - U1) = 3 (P1 - P0).
  EXPECT_NEAR((start.d1 - 3.0 * (points[1] - points[0])).norm(), 0.0, 1e-12);
  EXPECT_NEAR((end.d1 - 3.0 * (points[9] - points[8])).norm(), 0.0, 1e-12);
}

TEST(ClampedBSpline, FourPointsIsTheBezierCurve)
{
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 2}, {3, 2}, {4, 0}};
  const CubicBSpline spline = CubicBSpline::clamped(p);
  ASSERT_EQ(spline.span_count(), 1);
  for (double t = 0.0; t <= 1.0; t += 0.125) {
    const double b = 1.0 - t;
    const Eigen::Vector2d bezier = b * b * b * p[0] + 3 * b * b * t * p[1] + 3 * b * t * t * p[2] + t * t * t * p[3];
    EXPECT_NEAR((spline.position(t) - bezier).norm(), 0.0, 1e-12) << "t = " << t;
  }
}

TEST(ClampedBSpline, InteriorSpansAreUniformBSplineSpans)
{
  // Away from the clamped ends (spans 2 .. K-3) the knots are uniform, so the clamped spline must
  // coincide with the uniform (periodic) B-spline built from the same points.
  const auto points = ten_points();
  const CubicBSpline clamped = CubicBSpline::clamped(points);
  const CubicBSpline uniform = CubicBSpline::periodic(points);
  // Clamped span i uses points i .. i+3; periodic span j uses j-1 .. j+2: j = i + 1.
  for (int i = 2; i <= clamped.span_count() - 3; ++i) {
    for (double t = 0.0; t <= 1.0; t += 0.25) {
      EXPECT_NEAR((clamped.position(i + t) - uniform.position(i + 1 + t)).norm(), 0.0, 1e-11) << i << " " << t;
    }
  }
}

TEST(ClampedBSpline, IsC2AtInteriorKnots)
{
  const CubicBSpline spline = CubicBSpline::clamped(ten_points());
  for (int knot = 1; knot < spline.span_count(); ++knot) {
    const SplineDerivatives right = spline.evaluate(knot);
    // Left limit from the previous span's polynomial at t = 1.
    const CubicBSpline::SpanPolynomial& c = spline.span(knot - 1);
    const Eigen::Vector2d left_p(c.x[0] + c.x[1] + c.x[2] + c.x[3], c.y[0] + c.y[1] + c.y[2] + c.y[3]);
    const Eigen::Vector2d left_d1(c.x[1] + 2 * c.x[2] + 3 * c.x[3], c.y[1] + 2 * c.y[2] + 3 * c.y[3]);
    const Eigen::Vector2d left_d2(2 * c.x[2] + 6 * c.x[3], 2 * c.y[2] + 6 * c.y[3]);
    EXPECT_NEAR((left_p - right.p).norm(), 0.0, 1e-11) << knot;
    EXPECT_NEAR((left_d1 - right.d1).norm(), 0.0, 1e-11) << knot;
    EXPECT_NEAR((left_d2 - right.d2).norm(), 0.0, 1e-10) << knot;
  }
}

TEST(ClampedBSpline, PartitionOfUnityReproducesLinearData)
{
  // Equally spaced collinear control points on a clamped knot vector give a straight segment
  // (affine invariance): every point lies on the line and the ends are the end points.
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 7; ++k) points.push_back({3.0 * k, 2.0 * k + 1.0});
  const CubicBSpline spline = CubicBSpline::clamped(points);
  for (double u = 0.0; u <= spline.parameter_end(); u += 0.1) {
    const Eigen::Vector2d p = spline.position(u);
    EXPECT_NEAR(p.y() - (2.0 / 3.0 * p.x() + 1.0), 0.0, 1e-12) << u;
  }
}

TEST(BSplineDerivatives, MatchFiniteDifferences)
{
  for (const bool periodic : {false, true}) {
    const CubicBSpline spline =
        periodic ? CubicBSpline::periodic(fixtures::wiggly_points()) : CubicBSpline::clamped(fixtures::wiggly_points());
    const double h = 1e-5;
    for (double u = 0.13; u < spline.parameter_end() - 0.1; u += 0.37) {
      if (std::abs(u - std::round(u)) < 1e-3) continue;  // d3 jumps at knots
      const SplineDerivatives d = spline.evaluate(u);
      const SplineDerivatives plus = spline.evaluate(u + h);
      const SplineDerivatives minus = spline.evaluate(u - h);
      EXPECT_NEAR(((plus.p - minus.p) / (2 * h) - d.d1).norm(), 0.0, 1e-6 * (1 + d.d1.norm())) << u;
      EXPECT_NEAR(((plus.d1 - minus.d1) / (2 * h) - d.d2).norm(), 0.0, 1e-6 * (1 + d.d2.norm())) << u;
      EXPECT_NEAR(((plus.d2 - minus.d2) / (2 * h) - d.d3).norm(), 0.0, 1e-6 * (1 + d.d3.norm())) << u;
    }
  }
}

TEST(PeriodicBSpline, IsC2AcrossTheSeamAndWraps)
{
  const CubicBSpline spline = CubicBSpline::periodic(fixtures::wiggly_points());
  EXPECT_TRUE(spline.is_periodic());
  ASSERT_EQ(spline.span_count(), 8);
  const SplineDerivatives start = spline.evaluate(0.0);
  const CubicBSpline::SpanPolynomial& c = spline.span(7);
  const Eigen::Vector2d end_p(c.x[0] + c.x[1] + c.x[2] + c.x[3], c.y[0] + c.y[1] + c.y[2] + c.y[3]);
  const Eigen::Vector2d end_d1(c.x[1] + 2 * c.x[2] + 3 * c.x[3], c.y[1] + 2 * c.y[2] + 3 * c.y[3]);
  const Eigen::Vector2d end_d2(2 * c.x[2] + 6 * c.x[3], 2 * c.y[2] + 6 * c.y[3]);
  EXPECT_NEAR((end_p - start.p).norm(), 0.0, 1e-11);
  EXPECT_NEAR((end_d1 - start.d1).norm(), 0.0, 1e-11);
  EXPECT_NEAR((end_d2 - start.d2).norm(), 0.0, 1e-10);
  EXPECT_NEAR((spline.position(-0.3) - spline.position(7.7)).norm(), 0.0, 1e-11);
  EXPECT_NEAR((spline.position(8.3) - spline.position(0.3)).norm(), 0.0, 1e-11);
  // u = 0 sits beside the first control point: C(0) = (P[-1] + 4 P[0] + P[1]) / 6.
  const auto p = fixtures::wiggly_points();
  EXPECT_NEAR((start.p - (p[7] + 4 * p[0] + p[1]) / 6.0).norm(), 0.0, 1e-12);
}

TEST(BSpline, RefusesTooFewControlPoints)
{
  EXPECT_THROW(CubicBSpline::clamped({{0, 0}, {1, 0}, {2, 1}}), std::invalid_argument);
  EXPECT_THROW(CubicBSpline::periodic({{0, 0}, {1, 0}}), std::invalid_argument);
}
