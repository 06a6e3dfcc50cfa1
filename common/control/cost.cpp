#include "control/cost.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace curvetrack::control {

std::string CostWeights::validation_error() const
{
  std::ostringstream why;
  if (!Q.allFinite() || !r.allFinite()) why << "Q and R must be finite";
  else if (!Q.isApprox(Q.transpose(), 1e-12)) why << "Q must be symmetric";
  else if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Q).eigenvalues().minCoeff() < -1e-12) why << "Q must be positive semi-definite";
  else if (!(r.array() > 0.0).all()) why << "R must be diagonal with positive entries";
  return why.str();
}

double state_cost(const Eigen::Vector3d& e, const Eigen::Matrix3d& Q) { return e.dot(Q * e); }

namespace {
// (1+z) ln(1+z) + (1-z) ln(1-z) for |z| <= 1, with 0 ln 0 = 0.
double tanh_cost_shape(double z)
{
  z = std::min(1.0, std::abs(z));
  const double a = std::log1p(z) * (1.0 + z);
  const double b = z < 1.0 ? (1.0 - z) * std::log1p(-z) : 0.0;
  return a + b;
}
}  // namespace

double input_cost_1d(double u_tilde, double lam, double r) { return lam * lam * r * tanh_cost_shape(u_tilde / lam); }

double input_cost(const Eigen::Vector2d& u_tilde, const FeedbackBounds& bounds, const Eigen::Vector2d& r)
{
  double u = 0.0;
  for (int j = 0; j < 2; ++j) u += input_cost_1d(u_tilde[j], bounds.for_sign(j, u_tilde[j]), r[j]);
  return u;
}

double heading_rate_cost(double heading_rate, double u_bar_w, double weight)
{
  const double d = heading_rate - u_bar_w;
  return weight * d * d;
}

double input_cost_1d_quadrature(double u_tilde, double lam, double r, int panels)
{
  // 5-point Gauss-Legendre per panel; the integrand 2 lam r atanh(s/lam) is smooth for |u| < lam.
  static const double node[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static const double weight[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
  const double h = u_tilde / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += weight[i] * std::atanh((mid + 0.5 * h * node[i]) / lam);
  }
  return 2.0 * lam * r * sum * 0.5 * h;
}

}  // namespace curvetrack::control
