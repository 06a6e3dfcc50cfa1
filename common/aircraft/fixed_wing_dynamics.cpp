#include "aircraft/fixed_wing_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace curvetrack::aircraft {

using Vec13 = Eigen::Matrix<double, 13, 1>;

Eigen::Matrix3d RigidBodyState::rotation() const
{
  const double e0 = quaternion(0), e1 = quaternion(1), e2 = quaternion(2), e3 = quaternion(3);
  Eigen::Matrix3d R;
  R << e1 * e1 + e0 * e0 - e2 * e2 - e3 * e3, 2 * (e1 * e2 - e3 * e0), 2 * (e1 * e3 + e2 * e0),
      2 * (e1 * e2 + e3 * e0), e2 * e2 + e0 * e0 - e1 * e1 - e3 * e3, 2 * (e2 * e3 - e1 * e0),
      2 * (e1 * e3 - e2 * e0), 2 * (e2 * e3 + e1 * e0), e3 * e3 + e0 * e0 - e1 * e1 - e2 * e2;
  return R;
}

Eigen::Vector3d RigidBodyState::euler() const
{
  const double e0 = quaternion(0), e1 = quaternion(1), e2 = quaternion(2), e3 = quaternion(3);
  const double phi = std::atan2(2 * (e0 * e1 + e2 * e3), e0 * e0 + e3 * e3 - e1 * e1 - e2 * e2);
  double sin_theta = 2 * (e0 * e2 - e1 * e3);
  sin_theta = std::max(-1.0, std::min(1.0, sin_theta));
  const double theta = std::asin(sin_theta);
  const double psi = std::atan2(2 * (e0 * e3 + e1 * e2), e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3);
  return {phi, theta, psi};
}

void RigidBodyState::set_euler(double phi, double theta, double psi)
{
  const double cp = std::cos(phi / 2), sp = std::sin(phi / 2);
  const double ct = std::cos(theta / 2), st = std::sin(theta / 2);
  const double cs = std::cos(psi / 2), ss = std::sin(psi / 2);
  quaternion << cs * ct * cp + ss * st * sp, cs * ct * sp - ss * st * cp, cs * st * cp + ss * ct * sp,
      ss * ct * cp - cs * st * sp;
}

FixedWingDynamics::FixedWingDynamics(AircraftParams params) : params_(std::move(params))
{
  params_.validate();
  const auto& p = params_;
  const double g = p.Jx * p.Jz - p.Jxz * p.Jxz;
  gamma_[0] = g;
  gamma_[1] = p.Jxz * (p.Jx - p.Jy + p.Jz) / g;
  gamma_[2] = (p.Jz * (p.Jz - p.Jy) + p.Jxz * p.Jxz) / g;
  gamma_[3] = p.Jz / g;
  gamma_[4] = p.Jxz / g;
  gamma_[5] = (p.Jz - p.Jx) / p.Jy;
  gamma_[6] = p.Jxz / p.Jy;
  gamma_[7] = ((p.Jx - p.Jy) * p.Jx + p.Jxz * p.Jxz) / g;
  gamma_[8] = p.Jx / g;
}

AirData FixedWingDynamics::air_data(const Eigen::Vector3d& velocity_body, const Eigen::Vector3d& wind_body)
{
  const Eigen::Vector3d vr = velocity_body - wind_body;
  AirData a;
  a.airspeed = vr.norm();
  a.alpha = std::atan2(vr(2), vr(0));
  a.beta = a.airspeed > 1e-6 ? std::asin(std::max(-1.0, std::min(1.0, vr(1) / a.airspeed))) : 0.0;
  return a;
}

double FixedWingDynamics::lift_coefficient(double alpha) const
{
  const auto& p = params_;
  // The two exponentials overflow far from alpha0; clamp the exponent (sigma saturates anyway).
  const double a = std::min(60.0, -p.M * (alpha - p.alpha0));
  const double b = std::min(60.0, p.M * (alpha + p.alpha0));
  const double sigma = (1.0 + std::exp(a) + std::exp(b)) / ((1.0 + std::exp(a)) * (1.0 + std::exp(b)));
  const double linear = p.C_L_0 + p.C_L_alpha * alpha;
  const double plate = 2.0 * (alpha >= 0 ? 1.0 : -1.0) * std::sin(alpha) * std::sin(alpha) * std::cos(alpha);
  return (1.0 - sigma) * linear + sigma * plate;
}

double FixedWingDynamics::drag_coefficient(double alpha) const
{
  const auto& p = params_;
  const double cl = p.C_L_0 + p.C_L_alpha * alpha;
  return p.C_D_p + cl * cl / (kPi * p.e * p.aspect_ratio());
}

void FixedWingDynamics::forces_moments(const RigidBodyState& s, const ControlSurfaces& u,
                                       const Eigen::Vector3d& wind_body, Eigen::Vector3d& force,
                                       Eigen::Vector3d& moment) const
{
  const auto& P = params_;
  const double e0 = s.quaternion(0), e1 = s.quaternion(1), e2 = s.quaternion(2), e3 = s.quaternion(3);
  const double mg = P.mass * P.gravity;
  force << mg * 2 * (e1 * e3 - e2 * e0), mg * 2 * (e2 * e3 + e1 * e0), mg * (e3 * e3 + e0 * e0 - e1 * e1 - e2 * e2);

  const AirData air = air_data(s.velocity_body, wind_body);
  const double Va = std::max(air.airspeed, 0.1);  // the rate terms divide by Va
  const double alpha = air.alpha, beta = air.beta;
  const double p = s.rates_body(0), q = s.rates_body(1), r = s.rates_body(2);
  const double qbar_S = 0.5 * P.rho * Va * Va * P.S_wing;
  const double ca = std::cos(alpha), sa = std::sin(alpha);

  const double CL = lift_coefficient(alpha), CD = drag_coefficient(alpha);
  const double CX = -CD * ca + CL * sa;
  const double CXq = -P.C_D_q * ca + P.C_L_q * sa;
  const double CXde = -P.C_D_delta_e * ca + P.C_L_delta_e * sa;
  const double CZ = -CD * sa - CL * ca;
  const double CZq = -P.C_D_q * sa - P.C_L_q * ca;
  const double CZde = -P.C_D_delta_e * sa - P.C_L_delta_e * ca;
  const double cq = P.c * q / (2 * Va), bp = P.b * p / (2 * Va), br = P.b * r / (2 * Va);

  const double throttle = std::max(0.0, std::min(1.0, u.throttle));
  const double thrust = 0.5 * P.rho * P.S_prop * P.C_prop * ((P.k_motor * throttle) * (P.k_motor * throttle) - Va * Va);

  force(0) += qbar_S * (CX + CXq * cq + CXde * u.elevator) + thrust;
  force(1) += qbar_S * (P.C_Y_0 + P.C_Y_beta * beta + P.C_Y_p * bp + P.C_Y_r * br + P.C_Y_delta_a * u.aileron +
                        P.C_Y_delta_r * u.rudder);
  force(2) += qbar_S * (CZ + CZq * cq + CZde * u.elevator);

  moment(0) = qbar_S * P.b *
                  (P.C_ell_0 + P.C_ell_beta * beta + P.C_ell_p * bp + P.C_ell_r * br + P.C_ell_delta_a * u.aileron +
                   P.C_ell_delta_r * u.rudder) -
              P.k_T_p * (P.k_Omega * throttle) * (P.k_Omega * throttle);
  moment(1) = qbar_S * P.c * (P.C_m_0 + P.C_m_alpha * alpha + P.C_m_q * cq + P.C_m_delta_e * u.elevator);
  moment(2) = qbar_S * P.b *
              (P.C_n_0 + P.C_n_beta * beta + P.C_n_p * bp + P.C_n_r * br + P.C_n_delta_a * u.aileron +
               P.C_n_delta_r * u.rudder);
}

Vec13 FixedWingDynamics::pack(const RigidBodyState& s)
{
  Vec13 x;
  x << s.position_ned, s.velocity_body, s.quaternion, s.rates_body;
  return x;
}

RigidBodyState FixedWingDynamics::unpack(const Vec13& x)
{
  RigidBodyState s;
  s.position_ned = x.segment<3>(0);
  s.velocity_body = x.segment<3>(3);
  s.quaternion = x.segment<4>(6);
  s.rates_body = x.segment<3>(10);
  return s;
}

Vec13 FixedWingDynamics::derivatives(const Vec13& x, const ControlSurfaces& u, const Eigen::Vector3d& wind_body) const
{
  RigidBodyState s = unpack(x);
  s.quaternion.normalize();  // forces use a unit quaternion even mid-step
  Eigen::Vector3d f, m;
  forces_moments(s, u, wind_body, f, m);
  const double uu = s.velocity_body(0), vv = s.velocity_body(1), ww = s.velocity_body(2);
  const double p = s.rates_body(0), q = s.rates_body(1), r = s.rates_body(2);
  const double e0 = x(6), e1 = x(7), e2 = x(8), e3 = x(9);
  const double mass = params_.mass, Jy = params_.Jy;
  const double* G = gamma_;

  Vec13 d;
  d.segment<3>(0) = s.rotation() * s.velocity_body;
  d(3) = r * vv - q * ww + f(0) / mass;
  d(4) = p * ww - r * uu + f(1) / mass;
  d(5) = q * uu - p * vv + f(2) / mass;
  // Quaternion kinematics (eq. 3.16); the norm is restored after each step instead of by the
  // book's stiff stabilising term, which would limit the RK4 step.
  d(6) = 0.5 * (-p * e1 - q * e2 - r * e3);
  d(7) = 0.5 * (p * e0 + r * e2 - q * e3);
  d(8) = 0.5 * (q * e0 - r * e1 + p * e3);
  d(9) = 0.5 * (r * e0 + q * e1 - p * e2);
  d(10) = G[1] * p * q - G[2] * q * r + G[3] * m(0) + G[4] * m(2);
  d(11) = G[5] * p * r - G[6] * (p * p - r * r) + m(1) / Jy;
  d(12) = G[7] * p * q - G[1] * q * r + G[4] * m(0) + G[8] * m(2);
  return d;
}

RigidBodyState FixedWingDynamics::step(const RigidBodyState& s, const ControlSurfaces& u,
                                       const Eigen::Vector3d& wind_body, double h) const
{
  const Vec13 x = pack(s);
  const Vec13 k1 = derivatives(x, u, wind_body);
  const Vec13 k2 = derivatives(x + 0.5 * h * k1, u, wind_body);
  const Vec13 k3 = derivatives(x + 0.5 * h * k2, u, wind_body);
  const Vec13 k4 = derivatives(x + h * k3, u, wind_body);
  RigidBodyState next = unpack(x + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4));
  next.quaternion.normalize();
  return next;
}

}  // namespace curvetrack::aircraft
