// Parameters of curvetrack-controller.
#pragma once

#include <string>
#include <vector>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"

namespace curvetrack::controller {

struct ControllerParams {
  std::string kind = "irl";           // irl | plos | nlgl | bs
  std::string policy_file;            // irl: policy YAML flown from the start (version 0); "" = initial
  std::string basis = "trig9";        // irl without policy_file: basis of the LQR initial policy
  std::vector<double> basis_params{50.0};
  std::vector<double> q_diag{1.0, 1.0, 1.0};  // cost of the initial policy and of the baselines' cost rate
  std::vector<double> r_diag{1.0, 1.0};
  double sample_interval = 0.1;       // IRL interval T [s]
  double sample_spacing = 0.0;        // time between sample starts [s]; <= T: back to back
  bool publish_samples = true;        // irl only
  double control_period = 0.02;       // grid of the stale-state watchdog [s] (the sim's dt in lockstep)
  double state_timeout = 0.5;         // state older than this -> safe command [s]
  std::string heading_source = "heading";  // heading | course: the angle the error uses (docs/algorithm.md §10)
  double max_step_gap = 0.2;          // a state gap longer than this drops the open IRL interval [s]

  static config::Schema schema();
  static ControllerParams from(const config::ParameterSet& p);
};

}  // namespace curvetrack::controller
