#include "aircraft/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace curvetrack::aircraft {

namespace {
double clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }
double sign(double v) { return v >= 0.0 ? 1.0 : -1.0; }
}  // namespace

void AutopilotParams::validate() const
{
  const double all[] = {design_airspeed, bank_limit, pitch_limit, airspeed_min, airspeed_max, alpha_limit, roll_error_max,
                        roll_zeta, roll_ki, roll_command_time_constant, turn_rate_ki, pitch_error_max, pitch_zeta, altitude_separation, altitude_zeta,
                        airspeed_wn, airspeed_zeta, sideslip_kp, sideslip_ki, yaw_damper_kr, yaw_damper_washout};
  for (double v : all)
    if (!std::isfinite(v)) throw std::invalid_argument("autopilot parameters must be finite");
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("autopilot parameter ") + what);
  };
  require(design_airspeed > 0, "design_airspeed must be > 0");
  require(bank_limit > 0 && bank_limit < 1.4, "bank_limit must be in (0, 1.4) rad");
  require(pitch_limit > 0 && pitch_limit < 1.0, "pitch_limit must be in (0, 1) rad");
  require(airspeed_min > 0 && airspeed_max > airspeed_min, "airspeed_min/max must satisfy 0 < min < max");
  require(alpha_limit > 0 && alpha_limit < 1.0, "alpha_limit must be in (0, 1) rad");
  require(roll_error_max > 0 && pitch_error_max > 0, "*_error_max must be > 0");
  require(roll_zeta > 0 && pitch_zeta > 0 && altitude_zeta > 0 && airspeed_zeta > 0, "*_zeta must be > 0");
  require(roll_command_time_constant >= 0 && turn_rate_ki >= 0, "roll_command_time_constant/turn_rate_ki must be >= 0");
  require(roll_ki >= 0 && sideslip_ki >= 0 && sideslip_kp >= 0 && yaw_damper_kr >= 0, "gains must be >= 0");
  require(altitude_separation > 1, "altitude_separation must be > 1");
  require(airspeed_wn > 0, "airspeed_wn must be > 0");
  require(yaw_damper_washout > 0, "yaw_damper_washout must be > 0");
}

AutopilotGains design_autopilot(const FixedWingDynamics& model, const TrimResult& trim, const AutopilotParams& ap)
{
  ap.validate();
  if (!trim.feasible) throw std::invalid_argument("autopilot design: infeasible trim: " + trim.why_infeasible);
  const auto& P = model.params();
  const double Va = trim.airspeed;
  const double qbar_S = 0.5 * P.rho * Va * Va * P.S_wing;
  const double Gam = P.Jx * P.Jz - P.Jxz * P.Jxz;
  const double G3 = P.Jz / Gam, G4 = P.Jxz / Gam;
  AutopilotGains g;
  g.trim_elevator = trim.surfaces.elevator;
  g.trim_throttle = trim.surfaces.throttle;
  g.trim_pitch = trim.alpha;
  g.trim_lift_coefficient = model.lift_coefficient(trim.alpha) + P.C_L_delta_e * trim.surfaces.elevator;

  // Roll: phi'' = -a_phi1 phi' + a_phi2 delta_a  (eq. 5.26).
  const double C_p_p = G3 * P.C_ell_p + G4 * P.C_n_p;
  const double C_p_da = G3 * P.C_ell_delta_a + G4 * P.C_n_delta_a;
  g.a_phi1 = -qbar_S * P.b * C_p_p * P.b / (2 * Va);
  g.a_phi2 = qbar_S * P.b * C_p_da;
  g.kp_roll = P.aileron_limit / ap.roll_error_max * sign(g.a_phi2);
  g.roll_wn = std::sqrt(std::abs(g.a_phi2) * P.aileron_limit / ap.roll_error_max);
  g.kd_roll = (2 * ap.roll_zeta * g.roll_wn - g.a_phi1) / g.a_phi2;
  g.ki_roll = ap.roll_ki * g.kp_roll;

  // Pitch: theta'' = -a_theta1 theta' - a_theta2 theta + a_theta3 delta_e  (eq. 5.29).
  const double qbar_Sc = qbar_S * P.c;
  g.a_theta1 = -qbar_Sc * P.C_m_q * P.c / (2 * Va) / P.Jy;
  g.a_theta2 = -qbar_Sc * P.C_m_alpha / P.Jy;
  g.a_theta3 = qbar_Sc * P.C_m_delta_e / P.Jy;
  g.kp_pitch = P.elevator_limit / ap.pitch_error_max * sign(g.a_theta3);
  g.pitch_wn = std::sqrt(g.a_theta2 + P.elevator_limit / ap.pitch_error_max * std::abs(g.a_theta3));
  g.kd_pitch = (2 * ap.pitch_zeta * g.pitch_wn - g.a_theta1) / g.a_theta3;
  g.pitch_dc_gain = g.kp_pitch * g.a_theta3 / (g.a_theta2 + g.kp_pitch * g.a_theta3);

  // Altitude from pitch: h' ~ Va theta  (eq. 6.23-6.25).
  g.altitude_wn = g.pitch_wn / ap.altitude_separation;
  g.ki_altitude = g.altitude_wn * g.altitude_wn / (g.pitch_dc_gain * Va);
  g.kp_altitude = 2 * ap.altitude_zeta * g.altitude_wn / (g.pitch_dc_gain * Va);

  // Airspeed from throttle: Va' = -a_V1 Va + a_V2 delta_t  (eq. 5.36), with the model's drag polar.
  const double CD = model.drag_coefficient(trim.alpha);
  g.a_V1 = P.rho * Va * P.S_wing * CD / P.mass + P.rho * P.S_prop * P.C_prop * Va / P.mass;
  g.a_V2 = P.rho * P.S_prop * P.C_prop * P.k_motor * P.k_motor * trim.surfaces.throttle / P.mass;
  g.ki_airspeed = ap.airspeed_wn * ap.airspeed_wn / g.a_V2;
  g.kp_airspeed = (2 * ap.airspeed_zeta * ap.airspeed_wn - g.a_V1) / g.a_V2;

  g.rudder_sign = sign(P.C_n_delta_r);
  g.k_beta = ap.sideslip_kp;
  g.ki_beta = ap.sideslip_ki;
  g.k_r = ap.yaw_damper_kr;
  return g;
}

Autopilot::Autopilot(const FixedWingDynamics& model, AutopilotParams params)
    : aircraft_(model.params()), params_(params)
{
  params_.validate();
  const TrimResult trim = trim_level_flight(model, params_.design_airspeed);
  gains_ = design_autopilot(model, trim, params_);
}

void Autopilot::reset()
{
  roll_integral_ = altitude_integral_ = airspeed_integral_ = beta_integral_ = 0.0;
  yaw_rate_lowpass_ = 0.0;
  roll_command_ = roll_command_filtered_ = turn_rate_integral_ = 0.0;
}

ControlSurfaces Autopilot::update(const RigidBodyState& state, const AirData& air, const AutopilotCommand& cmd,
                                  double h)
{
  const auto& P = aircraft_;
  const auto& g = gains_;
  const Eigen::Vector3d eul = state.euler();
  const double phi = eul(0), theta = eul(1);
  const double p = state.rates_body(0), q = state.rates_body(1), r = state.rates_body(2);
  const double Va = std::max(air.airspeed, 1.0);
  const double gravity = P.gravity;
  ControlSurfaces out;

  // Lateral: turn rate -> bank -> aileron.
  double phi_demand = 0.0;
  if (cmd.roll) {
    phi_demand = *cmd.roll;
    turn_rate_integral_ = 0.0;
  } else {
    const double psi_dot = (q * std::sin(phi) + r * std::cos(phi)) / std::cos(theta);
    phi_demand = std::atan(Va * cmd.turn_rate_ned / gravity) + params_.turn_rate_ki * turn_rate_integral_;
    if (std::abs(phi_demand) < params_.bank_limit) turn_rate_integral_ += (cmd.turn_rate_ned - psi_dot) * h;
  }
  phi_demand = clamp(phi_demand, -params_.bank_limit, params_.bank_limit);
  const double tau = params_.roll_command_time_constant;
  roll_command_filtered_ += (phi_demand - roll_command_filtered_) * (tau > 0 ? 1.0 - std::exp(-h / tau) : 1.0);
  const double phi_c = roll_command_filtered_;
  roll_command_ = phi_c;
  const double roll_error = phi_c - phi;
  const double aileron_unsat = g.kp_roll * roll_error + g.ki_roll * roll_integral_ - g.kd_roll * p;
  out.aileron = clamp(aileron_unsat, -P.aileron_limit, P.aileron_limit);
  if (out.aileron == aileron_unsat) roll_integral_ += roll_error * h;  // anti-windup: integrate only unsaturated

  // Rudder: sideslip PI through the yaw moment plus a washed-out yaw damper.
  yaw_rate_lowpass_ += (r - yaw_rate_lowpass_) * (h / (params_.yaw_damper_washout + h));
  const double r_highpass = r - yaw_rate_lowpass_;
  const double rudder_unsat = g.rudder_sign * (g.k_beta * air.beta + g.ki_beta * beta_integral_) -
                              g.rudder_sign * g.k_r * r_highpass;
  out.rudder = clamp(rudder_unsat, -P.rudder_limit, P.rudder_limit);
  if (out.rudder == rudder_unsat) beta_integral_ += air.beta * h;

  // Longitudinal: altitude -> pitch -> elevator, with the steady-turn lift feed-forward
  // (1/cos(phi) more lift) and the turn's own pitch rate q = g sin(phi) tan(phi) / Va left undamped.
  const double height = -state.position_ned(2);
  const double altitude_error = cmd.altitude - height;
  const double cos_phi = std::max(std::cos(phi), 0.3);
  const double turn_pitch = g.trim_lift_coefficient * (1.0 / cos_phi - 1.0) / P.C_L_alpha *
                            (params_.design_airspeed / Va) * (params_.design_airspeed / Va);
  const double theta_unsat =
      g.trim_pitch + turn_pitch + g.kp_altitude * altitude_error + g.ki_altitude * altitude_integral_;
  const double theta_max = std::min(g.trim_pitch + params_.pitch_limit, (theta - air.alpha) + params_.alpha_limit);
  const double theta_c = clamp(theta_unsat, std::min(g.trim_pitch - params_.pitch_limit, theta_max), theta_max);
  if (theta_c == theta_unsat) altitude_integral_ += altitude_error * h;
  const double q_turn = gravity * std::sin(phi) * std::tan(std::max(-1.3, std::min(1.3, phi))) / Va;
  const double elevator_unsat = g.trim_elevator + g.kp_pitch * (theta_c - theta) - g.kd_pitch * (q - q_turn);
  out.elevator = clamp(elevator_unsat, -P.elevator_limit, P.elevator_limit);

  // Airspeed -> throttle.
  const double va_c = clamp(cmd.airspeed, params_.airspeed_min, params_.airspeed_max);
  const double airspeed_error = va_c - air.airspeed;
  const double throttle_unsat = g.trim_throttle + g.kp_airspeed * airspeed_error + g.ki_airspeed * airspeed_integral_;
  out.throttle = clamp(throttle_unsat, 0.0, 1.0);
  if (out.throttle == throttle_unsat) airspeed_integral_ += airspeed_error * h;
  return out;
}

}  // namespace curvetrack::aircraft
