// One interface for every path-tracking controller — the learned policy and the baselines — so the
// offline runner, the DDS controller service and the tests fly them interchangeably.
#pragma once

#include <Eigen/Core>
#include <string>

#include "control/frenet.hpp"
#include "core/input_box.hpp"
#include "path/path.hpp"

namespace curvetrack::control {

struct ControlContext {
  VehiclePose vehicle;              // current estimate of the vehicle pose
  path::PathPoint vtp;              // the virtual target point s(t) = s0 + v_d (t - t0)
  double v_d = 19.0;                // VTP speed [m/s]
  const path::Path* path = nullptr; // the reference path (look-ahead baselines need it)
};

struct ControlCommand {
  double u_v = 0.0;                                   // airspeed command [m/s]
  double u_w = 0.0;                                   // heading-rate command [rad/s]
  Eigen::Vector3d error = Eigen::Vector3d::Zero();    // Frenet error at the VTP
  Eigen::Vector2d u_bar = Eigen::Vector2d::Zero();    // feed-forward (v_d, v_d kappa_d)
  Eigen::Vector2d u_tilde = Eigen::Vector2d::Zero();  // (u_v, u_w) - u_bar
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string kind() const = 0;  // "irl", "plos", "nlgl", "bs"
  virtual const InputBox& box() const = 0;
  // Forget internal state (look-ahead hints) before a new episode.
  virtual void reset() {}
  virtual ControlCommand compute(const ControlContext& context) = 0;
};

}  // namespace curvetrack::control
