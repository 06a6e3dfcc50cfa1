#include "aircraft/wind.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace curvetrack::aircraft {

void DrydenParams::validate() const
{
  const double v[] = {sigma_u, sigma_v, sigma_w, L_u, L_v, L_w, airspeed};
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument("Dryden parameters must be finite");
  if (sigma_u < 0 || sigma_v < 0 || sigma_w < 0) throw std::invalid_argument("Dryden sigma_* must be >= 0");
  if (!(L_u > 0 && L_v > 0 && L_w > 0)) throw std::invalid_argument("Dryden L_* must be > 0");
  if (!(airspeed > 0)) throw std::invalid_argument("Dryden airspeed must be > 0");
}

DrydenParams DrydenParams::none() { return DrydenParams{}; }
DrydenParams DrydenParams::low_altitude_light() { return {1.06, 1.06, 0.7, 200.0, 200.0, 50.0, 19.0}; }
DrydenParams DrydenParams::low_altitude_moderate() { return {2.12, 2.12, 1.4, 200.0, 200.0, 50.0, 19.0}; }
DrydenParams DrydenParams::medium_altitude_light() { return {1.5, 1.5, 1.5, 533.0, 533.0, 533.0, 19.0}; }
DrydenParams DrydenParams::medium_altitude_moderate() { return {3.0, 3.0, 3.0, 533.0, 533.0, 533.0, 19.0}; }

DrydenParams DrydenParams::preset(const std::string& name)
{
  if (name == "none") return none();
  if (name == "low_altitude_light") return low_altitude_light();
  if (name == "low_altitude_moderate") return low_altitude_moderate();
  if (name == "medium_altitude_light") return medium_altitude_light();
  if (name == "medium_altitude_moderate") return medium_altitude_moderate();
  throw std::invalid_argument("unknown turbulence preset '" + name +
                              "' (none, low_altitude_light, low_altitude_moderate, medium_altitude_light, "
                              "medium_altitude_moderate)");
}

void discretize_lti(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h, Eigen::MatrixXd& Ad,
                    Eigen::MatrixXd& Qd)
{
  const long n = A.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = -A * h;
  M.topRightCorner(n, n) = B * B.transpose() * h;
  M.bottomRightCorner(n, n) = A.transpose() * h;
  const Eigen::MatrixXd E = M.exp();
  Ad = E.bottomRightCorner(n, n).transpose();
  Qd = Ad * E.topRightCorner(n, n);
  Qd = 0.5 * (Qd + Qd.transpose());
}

namespace {

// Two-state Dryden lateral/vertical filter: A, B in controllable canonical form, output row C.
void lateral_filter(double sigma, double L, double V, double h, Eigen::Matrix2d& Ad, Eigen::Matrix2d& chol,
                    Eigen::RowVector2d& C)
{
  const double a = V / L;
  Eigen::MatrixXd A(2, 2), B(2, 1), ad, qd;
  A << -2 * a, -a * a, 1, 0;
  B << 1, 0;
  discretize_lti(A, B, h, ad, qd);
  Ad = ad;
  const double K = sigma * std::sqrt(3.0 * a);
  C << K, K * a / std::sqrt(3.0);
  Eigen::LLT<Eigen::Matrix2d> llt(Eigen::Matrix2d(qd) + 1e-300 * Eigen::Matrix2d::Identity());
  chol = llt.matrixL();
}

}  // namespace

DrydenGust::DrydenGust(const DrydenParams& params, double step, std::uint64_t seed) : params_(params), h_(step)
{
  params_.validate();
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("Dryden step must be > 0");
  const double V = params_.airspeed;
  const double a = V / params_.L_u;
  ad_u_ = std::exp(-a * h_);
  qd_u_sqrt_ = std::sqrt((1.0 - std::exp(-2.0 * a * h_)) / (2.0 * a));
  c_u_ = params_.sigma_u * std::sqrt(2.0 * a);
  lateral_filter(params_.sigma_v, params_.L_v, V, h_, ad_v_, qd_v_chol_, c_v_);
  lateral_filter(params_.sigma_w, params_.L_w, V, h_, ad_w_, qd_w_chol_, c_w_);
  reset(seed);
}

void DrydenGust::reset(std::uint64_t seed)
{
  rng_.seed(seed);
  normal_.reset();
  draw_stationary();
}

// Start in the stationary distribution so there is no spin-up transient in the statistics.
void DrydenGust::draw_stationary()
{
  const double a_u = params_.airspeed / params_.L_u;
  x_u_ = normal_(rng_) / std::sqrt(2.0 * a_u);
  auto stationary = [&](double L) {
    // Stationary covariance of the canonical filter with unit-intensity input: solves A P + P A' + B B' = 0.
    const double a = params_.airspeed / L;
    Eigen::Matrix2d P;
    P << 1.0 / (4.0 * a), 0.0, 0.0, 1.0 / (4.0 * a * a * a);
    Eigen::Matrix2d Lc = P.llt().matrixL();
    return Eigen::Vector2d(Lc * Eigen::Vector2d(normal_(rng_), normal_(rng_)));
  };
  x_v_ = stationary(params_.L_v);
  x_w_ = stationary(params_.L_w);
  output_ << c_u_ * x_u_, c_v_ * x_v_, c_w_ * x_w_;
}

Eigen::Vector3d DrydenGust::step()
{
  x_u_ = ad_u_ * x_u_ + qd_u_sqrt_ * normal_(rng_);
  x_v_ = ad_v_ * x_v_ + qd_v_chol_ * Eigen::Vector2d(normal_(rng_), normal_(rng_));
  x_w_ = ad_w_ * x_w_ + qd_w_chol_ * Eigen::Vector2d(normal_(rng_), normal_(rng_));
  output_ << c_u_ * x_u_, c_v_ * x_v_, c_w_ * x_w_;
  return output_;
}

}  // namespace curvetrack::aircraft
