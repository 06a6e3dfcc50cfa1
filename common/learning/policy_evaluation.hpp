// Policy evaluation from IRL samples (docs/algorithm.md section 7): the Bellman residual
// e_i = rho_i + W' (sigma(x_e(t+T)) - sigma(x_e(t))) driven to zero by either
//  * `gradient`: the paper's normalised-gradient rule (44), one step per batch, or
//  * `least_squares`: the batch solve min_W sum e_i^2, refused when the batch is ill-conditioned.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "control/critic_basis.hpp"
#include "learning/irl_sample.hpp"

namespace curvetrack::learning {

enum class UpdateRule { gradient, least_squares };
UpdateRule parse_update_rule(const std::string& name);  // throws std::invalid_argument
std::string to_string(UpdateRule rule);

struct GradientRuleParams {
  double alpha = 0.1;  // learning rate alpha_c
  int passes = 1;      // applications of (44) per batch (the paper: 1)
  void validate() const;
};

struct LeastSquaresParams {
  // Refuse a batch whose column-equilibrated regressor has a larger 2-norm condition number.
  double max_condition = 1e6;
  // Refuse a batch with fewer than min_samples_per_weight * basis size samples.
  double min_samples_per_weight = 2.0;
  // Tikhonov term lambda ||W - W_prev||^2 (in equilibrated units); 0 = plain least squares.
  double ridge = 0.0;
  // > 0: relative weighting, each sample's residual divided by (1 + |rho_i| / rho_scale). Without
  // it the few samples of large transients (rho ~ 1e3) decide the fit and the near field
  // (rho ~ 1e-2), which the policy flies on the path, is fit to what is left (docs/method.md).
  double rho_scale = 0.0;
  void validate() const;
};

struct EvaluationResult {
  bool accepted = false;                     // false: batch refused, weights = previous
  std::string reason;                        // why refused
  Eigen::VectorXd weights;                   // W(k+1)
  double condition = 0.0;                    // condition number of the (equilibrated) regressor
  double relative_residual = 0.0;            // ||rho + A W|| / ||rho|| at the returned weights
  std::size_t samples = 0;
};

// The weight of sample i in the least-squares fit: 1, or 1 / (1 + |rho_i| / rho_scale).
double sample_weight(double rho, double rho_scale);

// The regressor A (rows d sigma_i') and rho of a batch.
void bellman_regressor(const control::CriticBasis& basis, const std::vector<IrlSample>& batch, Eigen::MatrixXd& A, Eigen::VectorXd& rho);

EvaluationResult evaluate_gradient(const control::CriticBasis& basis, const Eigen::VectorXd& W, const std::vector<IrlSample>& batch,
                                   const GradientRuleParams& params);

EvaluationResult evaluate_least_squares(const control::CriticBasis& basis, const Eigen::VectorXd& W, const std::vector<IrlSample>& batch,
                                        const LeastSquaresParams& params);

// ||W_new - W_old|| < tol (the paper's stopping test).
bool weights_converged(const Eigen::VectorXd& W_old, const Eigen::VectorXd& W_new, double tol);

}  // namespace curvetrack::learning
