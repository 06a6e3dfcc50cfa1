// The three baselines of the paper's section 5.3 (docs/algorithm.md section 8), behind the Controller
// interface, each saturated to the same actuator box. Gains are tuned once on the kinematic model
// (docs/method.md) and documented with their defaults here.
#pragma once

#include "control/controller.hpp"
#include "control/npfg.hpp"

namespace curvetrack::control {

// Speed channel shared by PLOS and NLGL, which steer only: u_v = sat(v_d - k_speed x_e) holds
// the vehicle at the VTP (x_e its along-track error). k_speed = 0 gives a constant v_d.
struct SpeedHoldParams {
  double k_speed = 0.2;  // [1/s]
};

// Pure pursuit + line of sight: u_w = sat(k_heading wrap(theta_d - psi) + k_cross d), theta_d the
// bearing to the point look_ahead metres along the path past the nearest point, d the signed
// cross-track distance to the nearest point, + = right of the path (so k_cross > 0 steers back).
struct PlosParams {
  double look_ahead = 40.0;   // [m]
  double k_heading = 1.0;     // [1/s]
  double k_cross = 0.01;      // [rad/(s m)]
  double search_window = 200; // [m] nearest-point search around the previous one
  SpeedHoldParams speed;
  void validate() const;      // throws std::invalid_argument
};

class PlosController final : public Controller {
 public:
  PlosController(PlosParams params, InputBox box);
  ControllerKind kind() const override { return ControllerKind::kPlos; }
  const InputBox& box() const override { return box_; }
  void reset() override { has_hint_ = false; }
  ControlCommand compute(const ControlContext& context) override;

 private:
  PlosParams params_;
  InputBox box_;
  bool has_hint_ = false;
  double s_hint_ = 0.0;
};

// NLGL (Park, Deyst, How 2004) in the production L1 form: L1 = damping period V / pi, target = the
// point of the path at distance L1 ahead of the vehicle, eta = angle from the velocity to it,
// u_w = sat(4 damping^2 V sin(eta) / L1). Fallback when the path is farther than L1: aim at the
// nearest point of the path (an intercept at right angles) until the circle reaches it.
struct NlglParams {
  double period = 15.0;        // L1 period [s]
  double damping = 0.75;       // L1 damping [-]
  double search_window = 200;  // [m]
  SpeedHoldParams speed;
  void validate() const;
};

class NlglController final : public Controller {
 public:
  NlglController(NlglParams params, InputBox box);
  ControllerKind kind() const override { return ControllerKind::kNlgl; }
  const InputBox& box() const override { return box_; }
  void reset() override { has_hint_ = false; }
  ControlCommand compute(const ControlContext& context) override;

 private:
  NlglParams params_;
  InputBox box_;
  bool has_hint_ = false;
  double s_hint_ = 0.0;
};

// Backstepping / Kanayama (1990) towards the moving VTP, errors in the body frame:
// u_v = sat(v_d cos e_psi + k_x e_x), u_w = sat(w_d + v_d (k_y e_y + k_psi sin e_psi)).
// Default k_y = k_psi^2 / 4 (critical damping of the linearised lateral loop).
struct BacksteppingParams {
  double k_x = 0.2;        // [1/s]
  double k_psi = 0.1;      // [1/m]
  double k_y = 0.0025;     // [1/m^2]
  void validate() const;
};

class BacksteppingController final : public Controller {
 public:
  BacksteppingController(BacksteppingParams params, InputBox box);
  ControllerKind kind() const override { return ControllerKind::kBs; }
  const InputBox& box() const override { return box_; }
  ControlCommand compute(const ControlContext& context) override;

 private:
  BacksteppingParams params_;
  InputBox box_;
};

// NPFG (npfg.hpp) with PX4's defaults: lateral acceleration -> heading rate a / v_a (coordinated
// turn), the speed channel of PLOS/NLGL (u_v = sat(u_bar_v - k_speed x_e)), raised only if the
// guidance asks for more airspeed to keep a bearing feasible in strong wind.
struct NpfgControllerParams {
  NpfgParams guidance;
  double search_window = 200;  // [m]
  SpeedHoldParams speed;
  void validate() const;
};

class NpfgController final : public Controller {
 public:
  NpfgController(NpfgControllerParams params, InputBox box);
  ControllerKind kind() const override { return ControllerKind::kNpfg; }
  const InputBox& box() const override { return box_; }
  void reset() override { has_hint_ = false; }
  ControlCommand compute(const ControlContext& context) override;

 private:
  NpfgControllerParams params_;
  InputBox box_;
  bool has_hint_ = false;
  double s_hint_ = 0.0;
};

}  // namespace curvetrack::control
