// Where a path's curvature changes — the "corners" of docs/algorithm.md section 9, where trackers
// overshoot because the feed-forward v_d kappa changes under them.
//
// A curvature change point is either
//   * a sign change of kappa (an S-bend: turning left -> right), at the linearly interpolated zero
//     crossing; samples with |kappa| < sign_epsilon_fraction * max|kappa| count as straight and are
//     skipped, so numerical noise on a straight segment is no sign change; or
//   * a peak of |dkappa/ds|: in each stretch of samples where |dkappa/ds| >= rate_fraction *
//     max|dkappa/ds|, the sample where it is largest — the middle of the plateau if it is flat
//     there (a linear ramp of kappa) — so entering and leaving a bend each give one.
// dkappa/ds is taken by central differences on the sampled path (periodic on a closed path).
// A path of constant curvature (a circle, a straight line) has no change points.
#pragma once

#include <vector>

namespace curvetrack::metrics {

// The path as sampled for tools (Path.samples): arc length and signed curvature.
struct PathProfile {
  std::vector<double> s;      // arc length [m], increasing
  std::vector<double> kappa;  // signed curvature [1/m]
  double length = 0.0;        // total arc length [m] (> s.back() or equal)
  bool closed = false;        // periodic: arc length wraps at length

  // Throws std::invalid_argument: sizes differ, s not increasing, non-finite values, length < s.back().
  void validate() const;
};

struct CurvatureEventParams {
  double rate_fraction = 0.25;           // of max |dkappa/ds|, in (0, 1]
  double sign_epsilon_fraction = 1e-3;   // of max |kappa|, in [0, 1)

  void validate() const;  // throws std::invalid_argument
};

// Arc lengths of the change points, ascending (duplicates closer than a sample spacing merged).
std::vector<double> curvature_change_points(const PathProfile& path, const CurvatureEventParams& params = {});

// Distance along the path between arc lengths a and b: |a - b|, or on a closed path the shorter way
// round (both taken modulo length).
double arc_distance(double a, double b, double length, bool closed);

// True if s lies within half_width of arc length of any of the points.
bool near_any(double s, const std::vector<double>& points, double half_width, double length, bool closed);

}  // namespace curvetrack::metrics
