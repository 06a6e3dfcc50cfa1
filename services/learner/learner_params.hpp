// Parameters of curvetrack-learner.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "learner/admissibility_probe.hpp"
#include "learner/episode_scheduler.hpp"
#include "learning/policy_evaluation.hpp"
#include "learning/safeguarded_improvement.hpp"
#include "learning/tracking_evaluation.hpp"

namespace curvetrack::learner {

struct LearnerParams {
  std::vector<std::string> vehicles{"/uav1"};  // namespaces whose samples train the one shared policy
  std::string basis = "trig9";
  std::vector<double> basis_params{50.0};
  std::string initial_policy_file;  // "" = the LQR initial policy (docs/algorithm.md section 7)
  learning::UpdateRule rule = learning::UpdateRule::least_squares;
  learning::GradientRuleParams gradient;
  learning::LeastSquaresParams least_squares;
  int batch_size = 200;
  int max_iterations = 30;
  double tolerance = 1e-3;
  bool relative_tolerance = false;            // converged on ||dW|| / ||W|| instead of ||dW||
  bool fixed_starts = false;                  // training: the same starts for every policy (common random numbers)
  int max_refused = 3;
  std::vector<double> q_diag{1.0, 1.0, 1.0};
  std::vector<double> r_diag{1.0, 1.0};
  std::string output_policy;                  // final policy YAML ("" = none)
  std::string checkpoint_file;                // written every iteration ("" = none)
  bool resume = true;                         // start from checkpoint_file if it exists
  bool training = false;                      // orchestrate episodes through sim/command
  double episode_duration = 20.0;             // [s] sim time
  double cut_radius = 300.0;                  // [m]
  learning::StartBox starts;
  std::uint64_t seed = 1;
  double reset_retry = 2.0;                   // [s] wall: resend a reset not acknowledged by sim/episode
  bool exit_when_done = true;                 // exit after convergence / max_iterations
  ProbeSettings probe;                        // training: admissibility probe of the initial policy first
  // How a fitted critic becomes the next policy: at once (plain policy iteration), or as a
  // candidate kept only once its own batch shows it better (learning/safeguarded_improvement.hpp).
  bool safeguarded = false;
  learning::SafeguardParams safeguard;
  std::optional<EpisodeAir> episode_air;  // training: the air of each episode (nullopt: the sim's)

  static config::Schema schema();
  static LearnerParams from(const config::ParameterSet& p);
};

}  // namespace curvetrack::learner
