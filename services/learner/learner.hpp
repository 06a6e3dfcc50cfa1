// The learner's policy iteration, without DDS: on-policy samples (of the published version, inside
// the compact set |x_e|, |y_e| <= cut_radius) are batched; a full batch is evaluated with the
// configured rule (common/learning) and the new weights become the next version. It stops when
// ||dW|| < tolerance, at max_iterations, or after max_refused refused batches in a row.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <map>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "control/cost.hpp"
#include "control/critic_basis.hpp"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/Policy.h"
#include "learner/checkpoint.hpp"
#include "learner/flight_sample.hpp"
#include "learner/learner_params.hpp"
#include "learning/irl_sample.hpp"
#include "learning/policy_file.hpp"
#include "learning/safeguarded_improvement.hpp"

namespace curvetrack::learner {

struct UpdateOutcome {
  bool accepted = false;
  std::string reason;  // why refused (the batch), or why the candidate was refused (safeguarded)
  // safeguarded: what became of the policy that flew the batch, its score and the next step.
  std::optional<learning::SafeguardVerdict> verdict;
  learning::BatchScore score;
  double step = 0.0;
  double delta = 0.0;
  double condition = 0.0;
  double residual = 0.0;
  std::size_t samples = 0;
};

class PolicyLearner {
 public:
  explicit PolicyLearner(LearnerParams params);

  // The initial policy for a mission (v_d, box): the checkpoint if resuming, else the initial
  // policy file, else LQR. Publishes as version 1 (or the checkpoint's version). Idempotent.
  void start(double v_d, const InputBox& box, const std::optional<Checkpoint>& resume = std::nullopt,
             const std::optional<learning::PolicyFile>& initial = std::nullopt);
  bool started() const { return started_; }

  // False when dropped (other version, outside the compact set, not finite, or finished).
  bool add_sample(const FlightSample& sample);
  // fixed_starts: the current version learns only from this episode on (its own sequence of starts;
  // in a fleet another vehicle may still fly an earlier episode when the new version reaches it).
  void set_first_episode(std::uint32_t episode) { first_episode_ = episode; }
  bool batch_ready() const { return !done() && batch_.ready(); }
  // Evaluates one batch; on acceptance the weights become the next version.
  UpdateOutcome update();

  bool converged() const { return converged_; }
  bool failed() const { return failed_; }
  bool done() const { return converged_ || failed_ || iteration_ >= params_.max_iterations; }

  int iteration() const { return iteration_; }
  std::uint32_t version() const { return version_; }
  const Eigen::VectorXd& weights() const { return W_; }
  const control::CriticBasis& basis() const { return *basis_; }
  std::uint64_t samples_received() const { return received_; }
  std::uint64_t samples_dropped() const { return dropped_; }
  std::size_t batch_fill() const { return batch_.size(); }
  double last_delta() const { return last_delta_; }
  double last_condition() const { return last_condition_; }
  double last_residual() const { return last_residual_; }
  const std::vector<double>& delta_history() const { return delta_history_; }
  // safeguarded: the best verified policy so far (nullptr before the first batch / when plain).
  const learning::SafeguardedImprovement* safeguard() const { return safeguard_ ? &*safeguard_ : nullptr; }

  curvetrack_msgs::msg::Policy policy_message() const;
  Checkpoint checkpoint(std::uint32_t next_episode) const;
  learning::PolicyFile policy_file() const;
  // eta: estimated seconds to max_iterations (-1 unknown).
  curvetrack_msgs::msg::LearnerStatus status(const std::string& phase, double eta) const;

 private:
  LearnerParams params_;
  std::shared_ptr<const control::CriticBasis> basis_;
  control::CostWeights cost_;
  learning::BatchAssembler batch_;
  bool started_ = false;
  double v_d_ = 0.0;
  InputBox box_;
  Eigen::VectorXd W_;
  int iteration_ = 0;
  std::uint32_t version_ = 0;
  bool converged_ = false;
  bool failed_ = false;
  int refused_in_row_ = 0;
  std::uint32_t last_foreign_episode_ = 0;  // fixed_starts: newest episode seen flown by another version
  std::uint32_t first_episode_ = 0;         // fixed_starts: earlier episodes are not learnt from
  struct EpisodeWindow {
    double start;  // first sample's interval start [s]
    bool closed;   // cut: nothing more of it is learnt from
  };
  std::map<std::uint32_t, EpisodeWindow> episode_windows_;  // fixed_starts
  std::uint64_t received_ = 0;
  std::uint64_t dropped_ = 0;
  double last_delta_ = 0.0;
  double last_condition_ = 0.0;
  double last_residual_ = 0.0;
  std::size_t last_batch_ = 0;
  std::vector<double> delta_history_;
  std::optional<learning::SafeguardedImprovement> safeguard_;
};

}  // namespace curvetrack::learner
