// Training configuration files (deploy/training/*.yaml) for `curvetrack-offline train`:
//
//   path: ../paths/training.yaml      # path file; relative paths are relative to this file
//   output: ../policies/default.yaml  # where the trained policy is written (same rule)
//   basis: trig9                      # control::make_basis name
//   basis_params: [50.0]
//   initial: lqr                      # lqr, or a list of weights (e.g. the paper's W(0))
//   rule: least_squares               # least_squares | gradient
//   alpha: 0.1                        # gradient rule (44): learning rate
//   passes: 1                         #   applications of (44) per batch
//   max_condition: 1.0e6              # least squares: refuse a batch above this condition number
//   ridge: 0.0                        #   Tikhonov pull towards the previous weights
//   rho_scale: 0.0                    #   > 0: residuals weighted 1 / (1 + |rho| / rho_scale)
//   batch_size: 200                   # samples N per evaluation
//   interval: 0.1                     # IRL interval T [s]
//   sample_spacing: 0.5               # time between sample starts in an episode [s]
//   dt: 0.02                          # control period [s]
//   episode_duration: 20.0            # [s]
//   cut_radius: 300.0                 # episodes cut beyond |x_e| or |y_e| [m]
//   starts: {x_e: 50, y_e: 50, psi_e: 3.141592653589793}
//   max_iterations: 30
//   tolerance: 1.0e-3                 # on ||dW||
//   relative_tolerance: false         # true: on ||dW|| / ||W||
//   fixed_starts: false               # true: the same starts for every evaluation
//   max_refused: 3
//   seed: 1
//   v_d: 19.0                         # optional: default the path file's v_d
//   box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}
//   Q: [[1,0,0],[0,1,0],[0,0,1]]
//   R: [[1,0],[0,1]]
//   probe_starts: 50                  # admissibility probe of the initial policy (0 = skip)
//
// Only `path` and `basis` are required; unknown keys are refused (InputError with file, key, line).
#pragma once

#include <memory>
#include <string>

#include "control/critic_basis.hpp"
#include "core/input_error.hpp"
#include "learning/policy_iteration.hpp"

namespace curvetrack::learning {

struct TrainingConfig {
  std::string source;             // the config file
  std::string path_file;          // resolved
  std::string output_file;        // resolved; empty = do not write
  std::shared_ptr<const control::CriticBasis> basis;
  bool initial_lqr = true;
  Eigen::VectorXd initial_weights;  // when !initial_lqr
  bool v_d_given = false;         // else the path file's v_d
  int v_d_line = 0;               // the config's v_d line when given (1-based)
  PolicyIterationSettings settings;
  int probe_starts = 50;
};

TrainingConfig load_training_config(const std::string& file);

}  // namespace curvetrack::learning
