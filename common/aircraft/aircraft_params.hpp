// Physical, aerodynamic and propulsion parameters of a fixed-wing aircraft in the form of
// Beard & McLain, "Small Unmanned Aircraft: Theory and Practice" (Princeton, 2012), ch. 3-4.
#pragma once

#include <string>

namespace curvetrack::aircraft {

struct AircraftParams {
  // Mass and inertia (body axes, x forward, y right, z down).
  double mass = 0.0;  // [kg]
  double Jx = 0.0, Jy = 0.0, Jz = 0.0, Jxz = 0.0;  // [kg m^2]
  // Geometry and air.
  double S_wing = 0.0;  // wing area [m^2]
  double b = 0.0;       // span [m]
  double c = 0.0;       // mean aerodynamic chord [m]
  double rho = 0.0;     // air density [kg/m^3]
  double e = 0.0;       // Oswald efficiency [-]
  double gravity = 9.81;  // [m/s^2]
  // Propulsion, the book's 2012 model (eq. 4.18): thrust = 1/2 rho S_prop C_prop ((k_motor dt)^2 - Va^2),
  // propeller torque -k_T_p (k_Omega dt)^2 about body x.
  double S_prop = 0.0, C_prop = 0.0, k_motor = 0.0, k_T_p = 0.0, k_Omega = 0.0;
  // Longitudinal coefficients (alpha, q, elevator).
  double C_L_0 = 0.0, C_L_alpha = 0.0, C_L_q = 0.0, C_L_delta_e = 0.0;
  double C_D_0 = 0.0, C_D_alpha = 0.0, C_D_p = 0.0, C_D_q = 0.0, C_D_delta_e = 0.0;
  double C_m_0 = 0.0, C_m_alpha = 0.0, C_m_q = 0.0, C_m_delta_e = 0.0;
  double M = 0.0;        // stall blending transition rate [-]
  double alpha0 = 0.0;   // stall angle of attack [rad]
  double epsilon = 0.0;  // (listed by the book; unused by the 2012 drag model)
  // Lateral coefficients (beta, p, r, aileron, rudder).
  double C_Y_0 = 0.0, C_Y_beta = 0.0, C_Y_p = 0.0, C_Y_r = 0.0, C_Y_delta_a = 0.0, C_Y_delta_r = 0.0;
  double C_ell_0 = 0.0, C_ell_beta = 0.0, C_ell_p = 0.0, C_ell_r = 0.0, C_ell_delta_a = 0.0, C_ell_delta_r = 0.0;
  double C_n_0 = 0.0, C_n_beta = 0.0, C_n_p = 0.0, C_n_r = 0.0, C_n_delta_a = 0.0, C_n_delta_r = 0.0;
  // Actuator limits and servo lag (not in the book's table: typical hobby-servo values).
  double elevator_limit = 0.6109;  // 35 deg [rad]
  double aileron_limit = 0.6109;   // [rad]
  double rudder_limit = 0.6109;    // [rad]
  double servo_time_constant = 0.02;  // first-order surface lag [s]; 0 = ideal
  double throttle_time_constant = 0.1;  // motor spin-up lag [s]; 0 = ideal

  std::string name;

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;

  double aspect_ratio() const { return b * b / S_wing; }
};

// The Aerosonde UAV of Beard & McLain (2012), Appendix E, Table E.2 (13.5 kg), as also
// published in the book's MATLAB parameter file `aerosonde.m` (e.g. repository
// shalabymhd/uav-simulator, aerosonde.m). Flies 15-30 m/s; trims at 19 m/s with alpha ~ 0.2 rad.
AircraftParams aerosonde_2012();

}  // namespace curvetrack::aircraft
