// Policy files (deploy/policies/*.yaml) — what `curvetrack-offline train` writes and the controller
// service loads:
//
//   basis: trig9                 # a name known to control::make_basis
//   basis_params: [50.0]         # basis-specific ([] if none)
//   weights: [w1, ..., wn]       # n = basis size; V(x_e) = W' sigma(x_e)
//   Q: [[1,0,0],[0,1,0],[0,0,1]] # state cost, symmetric PSD
//   R: [[1,0],[0,1]]             # input cost, diagonal, > 0
//   box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}
//   v_d: 19.0                    # VTP speed the policy was trained for [m/s]
//   iteration: 12                # optional metadata (policy-iteration index k,
//   converged: true              #   ||dW|| < tol, relative Bellman residual)
//   residual: 0.08
//
// The loader is strict: unknown keys, wrong types or sizes, non-finite numbers, an unknown basis
// and an infeasible v_d are refused with curvetrack::InputError (file, key, line).
#pragma once

#include <string>

#include "control/irl_controller.hpp"
#include "core/input_error.hpp"

namespace curvetrack::learning {

struct PolicyFile {
  control::CriticPolicy policy;
  double v_d = 19.0;
  int iteration = 0;
  bool converged = false;
  double residual = 0.0;
};

PolicyFile load_policy_file(const std::string& file);
PolicyFile parse_policy_yaml(const std::string& yaml_text, const std::string& source);
std::string policy_to_yaml(const PolicyFile& policy, const std::string& comment = "");
// Throws InputError if the file cannot be written.
void save_policy_file(const PolicyFile& policy, const std::string& file, const std::string& comment = "");

}  // namespace curvetrack::learning
