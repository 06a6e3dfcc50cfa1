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
  PlanarPose vehicle;               // current estimate of the vehicle pose (psi: the angle the error uses)
  path::PathPoint vtp;              // the virtual target point s(t) = s0 + v_d (t - t0)
  double v_d = 19.0;                // VTP speed [m/s]
  const path::Path* path = nullptr; // the reference path (look-ahead baselines need it)
  // The common feed-forward (feedforward.hpp), formed once by the caller for every controller.
  Eigen::Vector2d u_bar = Eigen::Vector2d::Zero();
  // What the estimator knows beyond the pose (ENU): path followers in wind need it.
  Eigen::Vector2d ground_velocity = Eigen::Vector2d::Zero();  // [m/s]
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();             // [m/s]
  double airspeed = 0.0;                                      // [m/s]
};

struct ControlCommand {
  double u_v = 0.0;                                   // airspeed command [m/s]
  double u_w = 0.0;                                   // heading-rate command [rad/s]
  Eigen::Vector3d error = Eigen::Vector3d::Zero();    // Frenet error at the VTP
  Eigen::Vector2d u_bar = Eigen::Vector2d::Zero();    // feed-forward (v_d, v_d kappa_d)
  Eigen::Vector2d u_tilde = Eigen::Vector2d::Zero();  // (u_v, u_w) - u_bar
};

// The laws, parsed once from their names (control/controller_factory.hpp: parse_controller_kind, to_string).
enum class ControllerKind { kIrl, kPlos, kNlgl, kBs, kNpfg };

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerKind kind() const = 0;
  virtual const InputBox& box() const = 0;
  // Forget internal state (look-ahead hints) before a new episode.
  virtual void reset() {}
  virtual ControlCommand compute(const ControlContext& context) = 0;
};

}  // namespace curvetrack::control
