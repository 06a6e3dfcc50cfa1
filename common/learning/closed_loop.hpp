// One closed-loop episode on the kinematic model: a Controller flies the vehicle after a VTP moving
// at v_d along a path (s(t) = s0 + v_d t; wrapping on closed paths, holding at the end of open
// ones). Used by the offline runner (episode, evaluate), the trainer (IRL samples) and the tests.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "control/controller.hpp"
#include "control/cost.hpp"
#include "control/feedforward.hpp"
#include "learning/irl_sample.hpp"
#include "model/kinematic_model.hpp"
#include "path/path.hpp"

namespace curvetrack::learning {

struct EpisodeSettings {
  double dt = 0.02;                       // control period [s]
  double duration = 60.0;                 // [s]
  double v_d = 19.0;                      // VTP speed [m/s]
  double s0 = 0.0;                        // VTP arc length at t = 0 [m]
  Eigen::Vector3d e0 = Eigen::Vector3d::Zero();  // initial Frenet error at the VTP
  control::CostWeights cost;              // for the cost column, J and rho
  // E += w (r - u_bar_w)^2 in J and rho, r the heading rate the vehicle arrives with (here the last
  // command): the controller's `heading_rate_cost` on its kinematic twin (control/cost.hpp); 0 = none
  double heading_rate_cost = 0.0;
  control::FeedforwardParams feedforward;                         // the controllers' common u_bar (paper by default)
  double cost_horizon = std::numeric_limits<double>::infinity();  // J integrates over [0, min(horizon, end)]
  double cut_radius = std::numeric_limits<double>::infinity();    // stop when |x_e| or |y_e| exceeds it
  double y_tolerance = 2.0;               // "on the path": |y_e| < y_tolerance [m]
  double sample_interval = 0.0;           // IRL interval T [s] (a multiple of dt); 0 = no samples
  double sample_spacing = 0.0;            // time between sample starts [s]; <= T means back to back
  std::uint32_t policy_version = 0;       // stamped on the samples
  bool record = false;                    // keep one row per step

  void validate() const;                  // throws std::invalid_argument
};

// One control step: state before the step, the command applied over it, E + U at its start.
struct EpisodeRow {
  double t, x, y, psi, s, x_d, y_d, psi_d, kappa_d, x_e, y_e, psi_e, u_v, u_w, cost;
};

struct EpisodeResult {
  std::vector<EpisodeRow> rows;           // if record
  std::vector<IrlSample> samples;         // if sample_interval > 0
  double cost = 0.0;                      // J over [0, min(cost_horizon, end)]
  double duration = 0.0;                  // simulated time [s]
  bool cut = false;                       // stopped by cut_radius
  bool path_end = false;                  // the VTP reached the end of an open path
  int outside_box = 0;                    // commands outside the controller's box
  // Last time |y_e| >= y_tolerance (-inf if never): converged by t_c iff last_off_path < t_c.
  double last_off_path = -std::numeric_limits<double>::infinity();
  Eigen::Vector3d final_error = Eigen::Vector3d::Zero();
  double max_position_error = 0.0;        // max over the run of max(|x_e|, |y_e|) [m]
};

class EpisodeRunner {
 public:
  explicit EpisodeRunner(const path::Path& path, model::KinematicModel model = model::KinematicModel());
  EpisodeResult run(control::Controller& controller, const EpisodeSettings& settings) const;
  const path::Path& path() const { return path_; }

 private:
  path::Path path_;  // cheap copy (shared immutable geometry)
  model::KinematicModel model_;
};

}  // namespace curvetrack::learning
