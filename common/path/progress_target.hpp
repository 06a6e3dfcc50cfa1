// A progress-adaptive target point: beyond the paper, a separate setting (controller `vtp: progress`,
// docs/method.md section 4). The paper's VTP (vtp.hpp) runs on time, s(t) = s0 + v_d t, whatever the
// vehicle can do: in a head wind stronger than u_v_max - v_d it runs away, and the Frenet error then
// measures the lag as much as the deviation from the path. This target keeps to the vehicle's progress:
//
//     ds/dt = clamp(v_t + k x_e, 0, rate_max),   v_t = ground velocity . path tangent at s  [m/s]
//                                                x_e = (p - p(s)) . tangent (> 0: vehicle ahead) [m]
//
// so it moves at the vehicle's own along-track ground speed and closes the along-track error with
// gain k [1/s]: x_e decays as exp(-k t) for any ground speed, and the error the controller sees is the
// cross-track and heading error. The mission's timing is kept only as far as the feed-forward's
// airspeed (wind_aware: ground speed v_d along the track) achieves it. It never runs backwards.
// Deterministic: the state advances by the given step only.
#pragma once

#include <Eigen/Core>

#include "path/path.hpp"
#include "path/vtp.hpp"

namespace curvetrack::path {

struct ProgressTargetParams {
  double gain = 0.5;       // k [1/s]: along-track error decay rate; > 0
  double rate_max = 40.0;  // [m/s] fastest the target moves (catching up with a vehicle ahead); > 0
};

class ProgressTarget {
 public:
  // Throws std::invalid_argument for a non-positive or non-finite gain or rate_max, and (open path)
  // s0 outside [0, length].
  ProgressTarget(Path path, ProgressTargetParams params, double s0);

  void restart(double s0);

  // The target now (before advance).
  VtpState current() const;

  // Moves the target over the step dt [s] >= 0 that ended with the vehicle at position [m] with
  // ground velocity [m/s] (ENU), the law taken at the step's start, and returns it. Non-finite inputs
  // or a negative dt leave it where it is.
  VtpState advance(double dt, const Eigen::Vector2d& position, const Eigen::Vector2d& ground_velocity);

  // The rate ds/dt the law gives at the current target for this vehicle [m/s].
  double rate(const Eigen::Vector2d& position, const Eigen::Vector2d& ground_velocity) const;

  const Path& path() const { return path_; }

 private:
  Path path_;
  ProgressTargetParams params_;
  double s_ = 0.0;  // unwrapped arc length since the start [m]
  double s0_ = 0.0;
};

}  // namespace curvetrack::path
