// The reference path of docs/algorithm.md section 2: a cubic B-spline through the waypoints as control
// points (clamped for open paths, periodic for closed ones), parametrised by arc length s.
//
// INTERFACE CONTRACT (written first so control/ and services can build against it).
//
// Arc length: 8-point Gauss-Legendre quadrature on a table of 64 sub-intervals per knot span, each
// halved further until the rule agrees with its halves to 1e-14 (relative error far below 1e-9).
// s -> u: binary search in that table, a cubic Hermite guess (~1e-5 m) and a safeguarded Newton
// step. at() is O(log n), allocation-free and thread-safe. kappa and dkappa/ds are analytic.
// A closed path starts (s = 0) at the spline's knot next to the first waypoint,
// (P_last + 4 P_first + P_second) / 6; an open one at the first waypoint itself.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "path/bspline.hpp"

namespace curvetrack::path {

// The path's geometry at one arc length.
struct PathPoint {
  double s = 0.0;          // arc length from the start [m]
  double x = 0.0;          // east [m]
  double y = 0.0;          // north [m]
  double psi = 0.0;        // tangent heading, from +x counter-clockwise, in (-pi, pi] [rad]
  double kappa = 0.0;      // signed curvature, + = turning left [1/m]
  double dkappa_ds = 0.0;  // [1/m^2]
};

class Path {
 public:
  // Throws std::invalid_argument with a clear message for fewer than 4 control points (open) or
  // 3 distinct ones (closed), non-finite numbers, or repeated consecutive waypoints. For a closed
  // path the last waypoint may repeat the first (as in Table 2); it is dropped.
  // Waypoints closer than kRepeatTolerance count as repeated. A spline whose tangent vanishes
  // (a cusp, e.g. a closed path whose waypoints are collinear) is refused too: heading undefined.
  Path(std::vector<Eigen::Vector2d> waypoints, bool closed);

  static constexpr double kRepeatTolerance = 1e-6;  // [m]

  bool closed() const;
  double length() const;
  const std::vector<Eigen::Vector2d>& control_points() const;

  // Geometry at arc length s. Open path: s is clamped to [0, length]. Closed: s wraps.
  // Throws std::invalid_argument for a non-finite s. dkappa/ds is right-sided at knots (it jumps there).
  PathPoint at(double s) const;

  // Arc length of the point of the path nearest to (x, y). With a hint, searches within
  // +-window of it first (cheap, for tracking); without, searches the whole path.
  // If the best point inside the window lies on its edge (and that edge is not an end of an open
  // path), the vehicle is nearer some other part of the path and the whole path is searched.
  // Throws std::invalid_argument for non-finite input or window <= 0.
  double nearest(double x, double y) const;
  double nearest(double x, double y, double s_hint, double window) const;

  // Points every ds of arc length (the last one at length() for open paths).
  std::vector<PathPoint> sample(double ds) const;

  // --- Lower level, for feasibility checks, tests and tools ---------------------------------
  // s mapped into the path's range: wrapped into [0, length) (closed) or clamped to [0, length].
  double normalize(double s) const;
  const CubicBSpline& spline() const;
  // Spline parameter u in [0, spline().parameter_end()] at arc length s (normalized first).
  double parameter_at(double s) const;
  // Arc length from u = 0 to u (u wrapped or clamped like the spline does).
  double arc_length_at_parameter(double u) const;
  // The geometry at spline parameter u, with s = arc_length_at_parameter(u).
  PathPoint at_parameter(double u) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;  // immutable after construction: cheap to copy, thread-safe to read
};

}  // namespace curvetrack::path
