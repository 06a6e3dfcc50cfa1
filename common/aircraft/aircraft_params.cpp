#include "aircraft/aircraft_params.hpp"

#include <cmath>
#include <stdexcept>

namespace curvetrack::aircraft {

namespace {
void require(bool ok, const char* field, const char* what)
{
  if (!ok) throw std::invalid_argument(std::string("aircraft parameter ") + field + ": " + what);
}
}  // namespace

void AircraftParams::validate() const
{
  const double all[] = {mass, Jx, Jy, Jz, Jxz, S_wing, b, c, rho, e, gravity, S_prop, C_prop, k_motor,
                        k_T_p, k_Omega, C_L_0, C_L_alpha, C_L_q, C_L_delta_e, C_D_0, C_D_alpha, C_D_p, C_D_q,
                        C_D_delta_e, C_m_0, C_m_alpha, C_m_q, C_m_delta_e, M, alpha0, epsilon, C_Y_0, C_Y_beta,
                        C_Y_p, C_Y_r, C_Y_delta_a, C_Y_delta_r, C_ell_0, C_ell_beta, C_ell_p, C_ell_r,
                        C_ell_delta_a, C_ell_delta_r, C_n_0, C_n_beta, C_n_p, C_n_r, C_n_delta_a, C_n_delta_r,
                        elevator_limit, aileron_limit, rudder_limit, servo_time_constant, throttle_time_constant};
  for (double v : all) require(std::isfinite(v), "(any)", "must be finite");
  require(mass > 0.0, "mass", "must be > 0");
  require(Jx > 0.0 && Jy > 0.0 && Jz > 0.0, "Jx/Jy/Jz", "must be > 0");
  require(Jx * Jz - Jxz * Jxz > 0.0, "Jxz", "inertia matrix must be positive definite (Jx Jz > Jxz^2)");
  require(S_wing > 0.0 && b > 0.0 && c > 0.0, "S_wing/b/c", "must be > 0");
  require(rho > 0.0, "rho", "must be > 0");
  require(e > 0.0 && e <= 1.0, "e", "must be in (0, 1]");
  require(gravity > 0.0, "gravity", "must be > 0");
  require(S_prop > 0.0 && C_prop > 0.0 && k_motor > 0.0, "S_prop/C_prop/k_motor", "must be > 0");
  require(M > 0.0, "M", "must be > 0");
  require(alpha0 > 0.0 && alpha0 < 1.5, "alpha0", "must be in (0, 1.5) rad");
  require(C_m_alpha < 0.0, "C_m_alpha", "must be < 0 (statically stable airframe)");
  require(elevator_limit > 0.0 && aileron_limit > 0.0 && rudder_limit > 0.0, "*_limit", "must be > 0");
  require(servo_time_constant >= 0.0 && throttle_time_constant >= 0.0, "*_time_constant", "must be >= 0");
}

AircraftParams aerosonde_2012()
{
  // Beard & McLain (2012), Appendix E, Table E.2 "Aerosonde UAV"; identical to the book's
  // MATLAB file aerosonde.m (repository shalabymhd/uav-simulator, aerosonde.m).
  AircraftParams p;
  p.name = "aerosonde_2012";
  p.mass = 13.5;  // [kg] (the later mavsim_public supplement uses 11 kg with revised coefficients)
  p.Jx = 0.8244;
  p.Jy = 1.135;
  p.Jz = 1.759;
  p.Jxz = 0.1204;
  p.S_wing = 0.55;
  p.b = 2.8956;
  p.c = 0.18994;
  p.S_prop = 0.2027;
  p.rho = 1.2682;
  p.k_motor = 80.0;
  p.k_T_p = 0.0;
  p.k_Omega = 0.0;
  p.e = 0.9;
  p.C_L_0 = 0.28;
  p.C_L_alpha = 3.45;
  p.C_L_q = 0.0;
  p.C_L_delta_e = -0.36;
  p.C_D_0 = 0.03;
  p.C_D_alpha = 0.30;
  p.C_D_p = 0.0437;
  p.C_D_q = 0.0;
  p.C_D_delta_e = 0.0;
  p.C_m_0 = -0.02338;
  p.C_m_alpha = -0.38;
  p.C_m_q = -3.6;
  p.C_m_delta_e = -0.5;
  p.C_Y_0 = 0.0;
  p.C_Y_beta = -0.98;
  p.C_Y_p = 0.0;
  p.C_Y_r = 0.0;
  p.C_Y_delta_a = 0.0;
  p.C_Y_delta_r = -0.17;
  p.C_ell_0 = 0.0;
  p.C_ell_beta = -0.12;
  p.C_ell_p = -0.26;
  p.C_ell_r = 0.14;
  p.C_ell_delta_a = 0.08;
  p.C_ell_delta_r = 0.105;
  p.C_n_0 = 0.0;
  p.C_n_beta = 0.25;
  p.C_n_p = 0.022;
  p.C_n_r = -0.35;
  p.C_n_delta_a = 0.06;
  p.C_n_delta_r = -0.032;
  p.C_prop = 1.0;
  p.M = 50.0;
  p.epsilon = 0.1592;
  p.alpha0 = 0.4712;
  return p;
}

}  // namespace curvetrack::aircraft
