#include "learning/policy_evaluation.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace curvetrack::learning {

UpdateRule parse_update_rule(const std::string& name)
{
  if (name == "gradient") return UpdateRule::gradient;
  if (name == "least_squares") return UpdateRule::least_squares;
  throw std::invalid_argument("unknown update rule '" + name + "' (expected gradient or least_squares)");
}

std::string to_string(UpdateRule rule) { return rule == UpdateRule::gradient ? "gradient" : "least_squares"; }

void GradientRuleParams::validate() const
{
  if (!(alpha > 0.0) || !std::isfinite(alpha)) throw std::invalid_argument("gradient rule: alpha must be finite and > 0");
  if (passes < 1) throw std::invalid_argument("gradient rule: passes must be >= 1");
}

void LeastSquaresParams::validate() const
{
  if (!(max_condition > 1.0)) throw std::invalid_argument("least squares: max_condition must be > 1");
  if (!(min_samples_per_weight >= 1.0)) throw std::invalid_argument("least squares: min_samples_per_weight must be >= 1");
  if (!(ridge >= 0.0) || !std::isfinite(ridge)) throw std::invalid_argument("least squares: ridge must be >= 0");
  if (!(rho_scale >= 0.0) || !std::isfinite(rho_scale))
    throw std::invalid_argument("least squares: rho_scale must be >= 0");
}

void bellman_regressor(const control::CriticBasis& basis, const std::vector<IrlSample>& batch, Eigen::MatrixXd& A, Eigen::VectorXd& rho)
{
  const int n = basis.size();
  A.resize(static_cast<Eigen::Index>(batch.size()), n);
  rho.resize(static_cast<Eigen::Index>(batch.size()));
  for (std::size_t i = 0; i < batch.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) = (basis.features(batch[i].e_end) - basis.features(batch[i].e_start)).transpose();
    rho[static_cast<Eigen::Index>(i)] = batch[i].rho;
  }
}

namespace {
double relative_residual(const Eigen::MatrixXd& A, const Eigen::VectorXd& rho, const Eigen::VectorXd& W)
{
  const double scale = rho.norm();
  return scale > 0.0 ? (rho + A * W).norm() / scale : (A * W).norm();
}
}  // namespace

EvaluationResult evaluate_gradient(const control::CriticBasis& basis, const Eigen::VectorXd& W, const std::vector<IrlSample>& batch,
                                   const GradientRuleParams& params)
{
  params.validate();
  EvaluationResult out;
  out.samples = batch.size();
  out.weights = W;
  if (batch.empty()) {
    out.reason = "empty batch";
    return out;
  }
  Eigen::MatrixXd A;
  Eigen::VectorXd rho;
  bellman_regressor(basis, batch, A, rho);
  Eigen::VectorXd w = W;
  const double N = static_cast<double>(batch.size());
  for (int pass = 0; pass < params.passes; ++pass) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(W.size());
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const Eigen::VectorXd ds = A.row(i).transpose();
      const double e = rho[i] + w.dot(ds);
      const double norm = ds.squaredNorm() + 1.0;
      step += ds / (norm * norm) * e;
    }
    w -= params.alpha / N * step;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const auto& sv = svd.singularValues();
  out.condition = sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : INFINITY;
  out.weights = w;
  out.accepted = w.allFinite();
  if (!out.accepted) {
    out.reason = "gradient step produced non-finite weights";
    out.weights = W;
  }
  out.relative_residual = relative_residual(A, rho, out.weights);
  return out;
}

EvaluationResult evaluate_least_squares(const control::CriticBasis& basis, const Eigen::VectorXd& W, const std::vector<IrlSample>& batch,
                                        const LeastSquaresParams& params)
{
  params.validate();
  EvaluationResult out;
  out.samples = batch.size();
  out.weights = W;
  const int n = basis.size();
  const double needed = params.min_samples_per_weight * n;
  if (static_cast<double>(batch.size()) < needed) {
    std::ostringstream why;
    why << "batch of " << batch.size() << " samples is too small for " << n << " weights (need >= " << needed << ")";
    out.reason = why.str();
    return out;
  }
  Eigen::MatrixXd A;
  Eigen::VectorXd rho;
  bellman_regressor(basis, batch, A, rho);
  const Eigen::MatrixXd A_raw = params.rho_scale > 0.0 ? A : Eigen::MatrixXd();
  const Eigen::VectorXd rho_raw = params.rho_scale > 0.0 ? rho : Eigen::VectorXd();
  if (params.rho_scale > 0.0) {
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const double w = sample_weight(rho[i], params.rho_scale);
      A.row(i) *= w;
      rho[i] *= w;
    }
  }
  // Equilibrate columns so the condition number measures collinearity, not feature units.
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (int j = 0; j < n; ++j)
    if (!(scale[j] > 0.0)) {
      out.condition = INFINITY;
      out.reason = "feature " + std::to_string(j) + " does not vary over the batch (no excitation)";
      return out;
    }
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  out.condition = sv[n - 1] > 0 ? sv[0] / sv[n - 1] : INFINITY;
  if (!(out.condition <= params.max_condition)) {
    std::ostringstream why;
    why << "ill-conditioned batch: condition number " << out.condition << " > " << params.max_condition;
    out.reason = why.str();
    return out;
  }
  Eigen::VectorXd z;  // weights in equilibrated units
  if (params.ridge > 0.0) {
    const Eigen::VectorXd z_prev = scale.cwiseProduct(W);
    const Eigen::MatrixXd normal = As.transpose() * As + params.ridge * Eigen::MatrixXd::Identity(n, n);
    z = normal.ldlt().solve(-As.transpose() * rho + params.ridge * z_prev);
  } else {
    z = svd.solve(-rho);
  }
  out.weights = z.cwiseQuotient(scale);
  out.accepted = out.weights.allFinite();
  if (!out.accepted) {
    out.reason = "least squares produced non-finite weights";
    out.weights = W;
  }
  // The residual of the plain Bellman equation (comparable across weightings).
  out.relative_residual =
      params.rho_scale > 0.0 ? relative_residual(A_raw, rho_raw, out.weights) : relative_residual(A, rho, out.weights);
  return out;
}

double sample_weight(double rho, double rho_scale)
{
  return rho_scale > 0.0 ? 1.0 / (1.0 + std::abs(rho) / rho_scale) : 1.0;
}

bool weights_converged(const Eigen::VectorXd& W_old, const Eigen::VectorXd& W_new, double tol) { return (W_new - W_old).norm() < tol; }

}  // namespace curvetrack::learning
