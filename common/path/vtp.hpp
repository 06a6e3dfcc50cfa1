// The virtual target point of docs/algorithm.md section 2: it moves along the path at constant speed,
//     s(t) = s0 + v_d (t - t0),
// looping on a closed path and holding at the end of an open one (end_reached then tells the
// controller the mission is over). It is a pure function of time, so a controller that restarts
// or loses the ground link computes the same VTP from the latched path and its clock.
#pragma once

#include "path/path.hpp"

namespace curvetrack::path {

struct VtpState {
  PathPoint point;          // the reference geometry at the VTP (point.s in the path's range)
  double travelled = 0.0;   // v_d (t - t0), unclamped [m]
  int lap = 0;              // closed paths: completed laps since s0 (negative before t0)
  bool end_reached = false; // open paths: the VTP holds at s = length
};

class VirtualTargetPoint {
 public:
  // Throws std::invalid_argument for v_d <= 0 or non-finite v_d, s0 or t0, and, on an open path,
  // s0 outside [0, length].
  VirtualTargetPoint(Path path, double v_d, double s0 = 0.0, double t0 = 0.0);

  // Start again from s0 at time t0 (same checks as the constructor).
  void restart(double s0, double t0);

  // Throws std::invalid_argument for a non-finite t. Before t0, an open path holds at its start.
  VtpState at(double t) const;

  const Path& path() const { return path_; }
  double v_d() const { return v_d_; }
  double s0() const { return s0_; }
  double t0() const { return t0_; }

 private:
  Path path_;
  double v_d_;
  double s0_ = 0.0;
  double t0_ = 0.0;
};

}  // namespace curvetrack::path
