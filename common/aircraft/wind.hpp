// Wind: a steady vector plus Dryden turbulence (MIL-F-8785C form, as in Beard & McLain 2012,
// section 4.4, Table 4.1), discretised exactly for a fixed step.
//
// Each gust channel is white noise of unit intensity through a shaping filter whose stationary
// variance is exactly sigma^2 (Taylor's frozen-turbulence hypothesis at a nominal airspeed V):
//   H_u(s) = sigma_u sqrt(2 V / L_u) / (s + V / L_u)
//   H_v(s) = sigma_v sqrt(3 V / L_v) (s + V / (sqrt(3) L_v)) / (s + V / L_v)^2   (same for w)
// (The book prints sqrt(2 V / (pi L)); its white noise is normalised differently. With unit
// intensity the form above gives variance sigma^2, which the tests check.)
// The discrete filters are the zero-order-hold-free exact ones: x_{k+1} = Ad x_k + w_k with
// w_k ~ N(0, Qd), Ad = exp(A h), Qd = integral_0^h exp(A t) B B' exp(A' t) dt (Van Loan).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

namespace curvetrack::aircraft {

struct DrydenParams {
  double sigma_u = 0.0, sigma_v = 0.0, sigma_w = 0.0;  // gust intensities, body axes [m/s]
  double L_u = 200.0, L_v = 200.0, L_w = 50.0;         // turbulence scale lengths [m]
  double airspeed = 19.0;  // nominal airspeed that maps the spatial spectrum to time [m/s]

  void validate() const;  // throws std::invalid_argument

  // Beard & McLain (2012) Table 4.1 (after MIL-F-8785C), altitude 50 m.
  static DrydenParams none();
  static DrydenParams low_altitude_light();     // sigma (1.06, 1.06, 0.7) m/s, L (200, 200, 50) m
  static DrydenParams low_altitude_moderate();  // sigma (2.12, 2.12, 1.4) m/s, L (200, 200, 50) m
  // Altitude 600 m: sigma 1.5 (light) / 3.0 (moderate) m/s on every axis, L = 533 m.
  static DrydenParams medium_altitude_light();
  static DrydenParams medium_altitude_moderate();
  // By name, for configuration files: "none", "low_altitude_light", "low_altitude_moderate",
  // "medium_altitude_light", "medium_altitude_moderate". Throws std::invalid_argument otherwise.
  static DrydenParams preset(const std::string& name);
};

// The three Dryden gust channels, advanced one fixed step h at a time.
class DrydenGust {
 public:
  DrydenGust(const DrydenParams& params, double step, std::uint64_t seed);

  // Advances one step and returns the gust (u, v, w) in body axes [m/s].
  Eigen::Vector3d step();
  Eigen::Vector3d current() const { return output_; }
  double step_size() const { return h_; }
  void reset(std::uint64_t seed);

 private:
  DrydenParams params_;
  double h_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  // u: scalar first-order; v, w: two-state filters in controllable canonical form.
  double ad_u_ = 0.0, qd_u_sqrt_ = 0.0, c_u_ = 0.0, x_u_ = 0.0;
  Eigen::Matrix2d ad_v_, ad_w_, qd_v_chol_, qd_w_chol_;
  Eigen::RowVector2d c_v_, c_w_;
  Eigen::Vector2d x_v_, x_w_;
  Eigen::Vector3d output_ = Eigen::Vector3d::Zero();
  void draw_stationary();
};

// Exact discretisation of dx = A x dt + B dW (unit intensity): Ad and Qd (Van Loan, 1978).
void discretize_lti(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h, Eigen::MatrixXd& Ad,
                    Eigen::MatrixXd& Qd);

}  // namespace curvetrack::aircraft
