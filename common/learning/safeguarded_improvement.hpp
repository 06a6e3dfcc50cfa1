// Safeguarded policy iteration: verify an improvement before keeping it.
//
// On a plant the critic cannot represent exactly — the 6-DOF airframe with its lagging autopilot,
// in gusts, seen through the estimator — the policy improved from a fitted critic can fly worse
// than the one it came from. So a new policy is a *candidate*:
//
//   W_c = W_i + step * (W_fit - W_i)      W_i the incumbent, W_fit the critic fitted to its batch
//
// The candidate flies its own batch from the same starts in the same air as the incumbent's
// (common random numbers: the learner's fixed starts with seeded winds and gusts), and replaces
// the incumbent only if that batch
//   * costs less: mean rho per sample below the incumbent's, and
//   * tracks no worse: the mean cost rate (rho / T) of its samples inside the tracking region
//     (small errors: the path-following part of each episode) at most (1 + tracking_tolerance)
//     times the incumbent's.
// Accepted: the next candidate comes from the new incumbent's own fit, with step = min(1, step *
// grow). Refused: step *= shrink and the next candidate comes again from the incumbent's fit; once
// step < min_step no verified improvement is left and the incumbent is final.
//
// Pure bookkeeping (no DDS, no plant): the learner service and the tests feed it batches.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "learning/irl_sample.hpp"

namespace curvetrack::learning {

// The errors of the path-following regime: a sample counts when it starts and ends inside.
struct TrackingRegion {
  double x_e = 10.0;   // [m]
  double y_e = 5.0;    // [m]
  double psi_e = 0.3;  // [rad]
  bool contains(const Eigen::Vector3d& e) const;
};

struct BatchScore {
  std::size_t samples = 0;
  double cost = 0.0;                 // mean rho per sample
  std::size_t tracking_samples = 0;  // samples inside the tracking region
  double tracking_rate = 0.0;        // mean rho / T over those [1/s]
};

BatchScore score_batch(const std::vector<IrlSample>& batch, const TrackingRegion& region);

struct SafeguardParams {
  double initial_step = 1.0;        // the first candidate's step towards the fit, (0, 1]
  double grow = 1.5;                // step after an acceptance (capped at 1)
  double shrink = 0.5;              // step after a refusal, (0, 1)
  double min_step = 0.05;           // below this the incumbent is final
  double tracking_tolerance = 0.0;  // relative slack on the tracking cost rate
  TrackingRegion region;
  void validate() const;  // throws std::invalid_argument naming the field
};

enum class SafeguardVerdict {
  kFirst,     // the first batch: its policy becomes the incumbent
  kAccepted,  // the candidate beat the incumbent and replaces it
  kRefused,   // the candidate was worse: a smaller step from the incumbent
  kFinished,  // refused with step < min_step: the incumbent is final
};
const char* to_string(SafeguardVerdict v);

class SafeguardedImprovement {
 public:
  explicit SafeguardedImprovement(SafeguardParams params);

  struct Decision {
    SafeguardVerdict verdict = SafeguardVerdict::kFirst;
    Eigen::VectorXd next;  // the policy to fly next (the incumbent itself when kFinished)
    double step = 0.0;     // the step that produced `next` (0 when kFinished)
    std::string reason;    // why refused, in numbers
  };

  // The batch the policy `flown` produced, scored, and the critic fitted to it.
  Decision offer(const Eigen::VectorXd& flown, const BatchScore& score, const Eigen::VectorXd& fit);

  bool has_incumbent() const { return incumbent_.has_value(); }
  const Eigen::VectorXd& incumbent() const { return incumbent_->weights; }
  const BatchScore& incumbent_score() const { return incumbent_->score; }
  double step() const { return step_; }
  int accepted() const { return accepted_; }
  int refused() const { return refused_; }

  // What a checkpoint needs to resume exactly.
  struct State {
    Eigen::VectorXd incumbent, incumbent_fit;
    BatchScore score;
    double step = 1.0;
    int accepted = 0, refused = 0;
  };
  std::optional<State> state() const;
  void restore(const State& s);

 private:
  struct Incumbent {
    Eigen::VectorXd weights, fit;
    BatchScore score;
  };
  bool better(const BatchScore& candidate, const BatchScore& incumbent, std::string* why) const;

  SafeguardParams params_;
  std::optional<Incumbent> incumbent_;
  double step_;
  int accepted_ = 0, refused_ = 0;
};

}  // namespace curvetrack::learning
