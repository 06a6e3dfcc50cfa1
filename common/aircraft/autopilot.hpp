// Successive-loop-closure autopilot (Beard & McLain 2012, ch. 6) flying an (airspeed, turn-rate)
// command, as a Pixhawk flies a guidance command:
//   roll    <- aileron   (PD + small I; gains from the roll transfer function, eq. 6.3-6.7)
//   turn    <- bank      (phi_c = atan(Va omega_c / g) + I on the turn-rate error, limited to
//                         +-bank_limit, through a first-order prefilter)
//   altitude<- pitch     (PI on altitude; inner PD pitch loop on elevator, eq. 6.19-6.25)
//   airspeed<- throttle  (PI, eq. 6.26-6.29)
//   sideslip<- rudder    (PI on beta plus a washed-out yaw damper)
// The inner gains are computed at construction from the model linearised at the trim at
// design_airspeed (no gain scheduling over the speed range), with the
// natural frequencies/damping in AutopilotParams; docs/aircraft.md lists the resulting numbers.
// The autopilot reads the true state (a well-tuned AHRS): the lag the tracker sees is the
// airframe's and the loops', not an estimator's.
#pragma once

#include <optional>

#include "aircraft/fixed_wing_dynamics.hpp"
#include "aircraft/trim.hpp"

namespace curvetrack::aircraft {

struct AutopilotParams {
  double design_airspeed = 19.0;     // trim point the gains are designed at [m/s]
  double bank_limit = 0.7854;        // 45 deg, ArduPlane's LIM_ROLL_CD default [rad]
  double pitch_limit = 0.35;         // |theta_c - theta_trim| limit [rad]
  double airspeed_min = 16.0;        // stall protection: commands below are raised (1.1 x the 14.5 m/s minimum trim speed) [m/s]
  // Stall protection on pitch: theta_c <= flight-path angle + alpha_limit, so the altitude loop
  // can never pull the wing past stall (alpha0 = 0.47 rad on the Aerosonde).
  double alpha_limit = 0.38;         // [rad]
  double airspeed_max = 30.0;        // [m/s]
  // Roll loop: aileron saturates at roll_error_max; zeta the closed-loop damping.
  double roll_error_max = 0.35;      // [rad]
  double roll_zeta = 0.9;
  double roll_ki = 0.3;              // [1/s] (times kp); trims the steady roll offset in turns
  // Bank demand shaping: a first-order prefilter (as ArduPlane/PX4 shape their roll demand), so
  // a heading-rate step gives a smooth ~first-order turn entry instead of an aileron kick.
  double roll_command_time_constant = 0.5;   // [s]; 0 = none
  // Turn-rate trim: phi_c += turn_rate_ki * integral(omega_c - psi_dot), which removes the few
  // percent by which body bank and wind-axis bank differ at the trim angle of attack.
  double turn_rate_ki = 0.5;         // [rad of bank per rad of heading error]
  // Pitch loop: elevator saturates at pitch_error_max.
  double pitch_error_max = 0.17;     // [rad]
  double pitch_zeta = 0.7;
  // Altitude loop: bandwidth = pitch loop bandwidth / separation.
  double altitude_separation = 10.0;
  double altitude_zeta = 0.9;
  // Airspeed (throttle) loop.
  double airspeed_wn = 0.8;          // [rad/s]
  double airspeed_zeta = 1.0;
  // Rudder: delta_r = sign(C_n_delta_r) (k_beta beta + ki_beta int beta) - sign(C_n_delta_r) k_r r_hp.
  // (The 2012 Aerosonde's C_Y_delta_r and C_n_delta_r disagree in sign, and the book's
  // side-force-based design then feeds back positively through the yaw moment; so the rudder
  // gains act through the yaw moment, which dominates.)
  double sideslip_kp = 3.0;
  double sideslip_ki = 0.5;          // [1/s]
  double yaw_damper_kr = 0.2;        // [s]
  double yaw_damper_washout = 1.0;   // high-pass time constant so a steady turn is not resisted [s]

  void validate() const;  // throws std::invalid_argument
};

struct AutopilotGains {
  double trim_elevator = 0.0, trim_throttle = 0.0, trim_pitch = 0.0, trim_lift_coefficient = 0.0;
  double a_phi1 = 0.0, a_phi2 = 0.0, roll_wn = 0.0, kp_roll = 0.0, kd_roll = 0.0, ki_roll = 0.0;
  double a_theta1 = 0.0, a_theta2 = 0.0, a_theta3 = 0.0, pitch_wn = 0.0, kp_pitch = 0.0, kd_pitch = 0.0;
  double pitch_dc_gain = 0.0;
  double altitude_wn = 0.0, kp_altitude = 0.0, ki_altitude = 0.0;
  double a_V1 = 0.0, a_V2 = 0.0, kp_airspeed = 0.0, ki_airspeed = 0.0;
  double k_beta = 0.0, ki_beta = 0.0, k_r = 0.0, rudder_sign = 1.0;
};

// Gains by the book's design rules at the given trim. Throws std::invalid_argument if the
// trim is infeasible.
AutopilotGains design_autopilot(const FixedWingDynamics& model, const TrimResult& trim,
                                const AutopilotParams& params);

struct AutopilotCommand {
  double airspeed = 19.0;           // [m/s]
  double turn_rate_ned = 0.0;       // d(psi_NED)/dt, + = clockwise seen from above [rad/s]
  double altitude = 100.0;          // height above ground (up) [m]
  std::optional<double> roll;       // if set, fly this bank angle instead of the turn rate [rad]
};

class Autopilot {
 public:
  Autopilot(const FixedWingDynamics& model, AutopilotParams params);  // designs at params.design_airspeed

  const AutopilotParams& params() const { return params_; }
  const AutopilotGains& gains() const { return gains_; }

  // Clears integrators and filters (bumpless restart from trim).
  void reset();
  // One control update at the step h; surfaces before actuator saturation/lag.
  ControlSurfaces update(const RigidBodyState& state, const AirData& air, const AutopilotCommand& command, double h);
  double roll_command() const { return roll_command_; }

 private:
  AircraftParams aircraft_;  // a copy, so the autopilot stays valid when its owner moves
  AutopilotParams params_;
  AutopilotGains gains_;
  double roll_integral_ = 0.0, altitude_integral_ = 0.0, airspeed_integral_ = 0.0, beta_integral_ = 0.0;
  double yaw_rate_lowpass_ = 0.0;
  double roll_command_filtered_ = 0.0, turn_rate_integral_ = 0.0;
  double roll_command_ = 0.0;
};

}  // namespace curvetrack::aircraft
