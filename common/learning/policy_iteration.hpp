// IRL policy iteration (docs/algorithm.md section 7, Algorithm 1) on the kinematic model: fly the current
// policy from random starts in the training box (episodes cut beyond cut_radius), collect on-policy
// samples of interval T, evaluate (gradient or least squares), improve (the new W is the new
// policy), stop when ||dW|| < tolerance.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/irl_controller.hpp"
#include "learning/closed_loop.hpp"
#include "learning/policy_evaluation.hpp"
#include "learning/tracking_evaluation.hpp"

namespace curvetrack::learning {

struct PolicyIterationSettings {
  UpdateRule rule = UpdateRule::least_squares;
  GradientRuleParams gradient;
  LeastSquaresParams least_squares;
  int batch_size = 200;             // samples N per policy evaluation
  double interval = 0.1;            // IRL interval T [s]
  double sample_spacing = 0.5;      // time between sample starts within an episode [s]
  double dt = 0.02;                 // control period [s]
  double episode_duration = 20.0;   // [s]
  double cut_radius = 300.0;        // [m] (the paper's compact set)
  StartBox starts;                  // initial errors
  int max_iterations = 30;
  double tolerance = 1e-3;          // on ||W(k+1) - W(k)||
  bool relative_tolerance = false;  // true: on ||W(k+1) - W(k)|| / ||W(k+1)|| (scale-free)
  bool fixed_starts = false;        // true: every evaluation flies the same starts (common random
                                    // numbers: W changes only because the policy did)
  int max_refused = 3;              // consecutive refused batches before giving up
  std::uint64_t seed = 1;
  double v_d = 19.0;
  control::CostWeights cost;
  InputBox box;
  void validate() const;            // throws std::invalid_argument
};

struct IterationRecord {
  int k = 0;                        // index of the new weights W(k)
  Eigen::VectorXd weights;
  double delta = 0.0;               // ||W(k) - W(k-1)||
  double relative_delta = 0.0;      // delta / ||W(k)||
  std::size_t samples = 0;
  std::size_t episodes = 0;         // episodes flown for the batch
  std::size_t cut_episodes = 0;     // of which cut at cut_radius
  double condition = 0.0;
  double residual = 0.0;            // relative Bellman residual
  bool accepted = true;
  std::string reason;               // why refused
};

struct TrainingResult {
  Eigen::VectorXd weights;
  bool converged = false;
  bool failed = false;              // stopped by max_refused
  int iterations = 0;
  double residual = 0.0;
  std::vector<IterationRecord> history;
};

class PolicyIteration {
 public:
  PolicyIteration(const path::Path& path, std::shared_ptr<const control::CriticBasis> basis, PolicyIterationSettings settings);

  // The policy of weights W under the settings' cost and box.
  control::CriticPolicy policy(const Eigen::VectorXd& W) const;

  // N on-policy samples of W, stamped with version; episodes/cut counts out.
  std::vector<IrlSample> collect(const Eigen::VectorXd& W, std::uint32_t version, StartSampler& sampler, std::size_t* episodes,
                                 std::size_t* cut) const;

  // The whole iteration from W0; on_iteration is called after every evaluation (for logging).
  TrainingResult run(const Eigen::VectorXd& W0, const std::function<void(const IterationRecord&)>& on_iteration = {}) const;

  // Admissibility probe: the fraction of probe starts that W brings to the path.
  TrackingSummary probe(const Eigen::VectorXd& W, int starts, std::uint64_t seed) const;

  const PolicyIterationSettings& settings() const { return settings_; }
  const control::CriticBasis& basis() const { return *basis_; }

 private:
  EpisodeRunner runner_;
  std::shared_ptr<const control::CriticBasis> basis_;
  PolicyIterationSettings settings_;
};

// The LQR of the linearised error dynamics for (v_d, Q, R), mapped onto the basis.
Eigen::VectorXd lqr_initial_weights(const control::CriticBasis& basis, double v_d, const control::CostWeights& cost);

}  // namespace curvetrack::learning
