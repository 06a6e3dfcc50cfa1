// Parameters of curvetrack-controller.
#pragma once

#include <string>
#include <vector>

#include "config/parameter_set.hpp"
#include "config/schema.hpp"
#include "control/controller_factory.hpp"
#include "control/feedforward.hpp"
#include "path/progress_target.hpp"

namespace curvetrack::controller {

// Where the controller's target point is on the path (controller `vtp`).
enum class TargetMode { kTime, kProgress };

struct ControllerParams {
  // The vehicles one process serves, each on its own topics (NS/state -> NS/control/command, ...),
  // one participant for all (fleet training); empty: the node's namespace alone.
  std::vector<std::string> vehicles;
  control::ControllerKind kind = control::ControllerKind::kIrl;
  std::string policy_file;            // irl: policy YAML flown from the start (version 0); "" = initial
  std::string basis = "trig9";        // irl without policy_file: basis of the LQR initial policy
  std::vector<double> basis_params{50.0};
  std::vector<double> q_diag{1.0, 1.0, 1.0};  // cost the LQR initial policy is designed for
  std::vector<double> r_diag{1.0, 1.0};
  // The yardstick of control/tracking's cost_rate, the same for every kind (Table 1: I3, I2); a
  // learned policy's own cost (which its IRL samples integrate) may differ.
  std::vector<double> tracking_q_diag{1.0, 1.0, 1.0};
  std::vector<double> tracking_r_diag{1.0, 1.0};
  control::FeedforwardParams feedforward;  // u_bar for every kind
  double sample_interval = 0.1;       // IRL interval T [s]
  double sample_spacing = 0.0;        // time between sample starts [s]; <= T: back to back
  bool publish_samples = true;        // irl only
  double control_period = 0.02;       // grid of the stale-state watchdog [s] (the sim's dt in lockstep)
  double state_timeout = 0.5;         // state older than this -> safe command [s]
  std::string heading_source = "heading";  // heading | course: the angle the error uses (docs/algorithm.md §10)
  double max_step_gap = 0.2;          // a state gap longer than this drops the open IRL interval [s]
  double lag_lead = 0.0;  // the law's error led this far over the heading-rate lag [s] (control/lag_lead.hpp)
  // irl samples: E += w (r - u_bar_w)^2 on the estimated heading rate r (control/cost.hpp); 0 = the paper's E
  double heading_rate_cost = 0.0;
  // time: the paper's VTP s = s0 + v_d t; progress: beyond the paper, path/progress_target.hpp.
  TargetMode vtp = TargetMode::kTime;
  path::ProgressTargetParams progress_target;  // vtp progress: gain k [1/s], rate_max [m/s]

  static config::Schema schema();
  static ControllerParams from(const config::ParameterSet& p);
};

}  // namespace curvetrack::controller
