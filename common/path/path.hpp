// The reference path of ALGORITHM.md section 2: a cubic B-spline through the waypoints as control
// points (clamped for open paths, periodic for closed ones), parametrised by arc length s.
//
// INTERFACE CONTRACT (written first so control/ and services can build against it).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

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
  Path(std::vector<Eigen::Vector2d> waypoints, bool closed);

  bool closed() const;
  double length() const;
  const std::vector<Eigen::Vector2d>& control_points() const;

  // Geometry at arc length s. Open path: s is clamped to [0, length]. Closed: s wraps.
  PathPoint at(double s) const;

  // Arc length of the point of the path nearest to (x, y). With a hint, searches within
  // +-window of it first (cheap, for tracking); without, searches the whole path.
  double nearest(double x, double y) const;
  double nearest(double x, double y, double s_hint, double window) const;

  // Points every ds of arc length (the last one at length() for open paths).
  std::vector<PathPoint> sample(double ds) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;  // immutable after construction: cheap to copy, thread-safe to read
};

}  // namespace curvetrack::path
