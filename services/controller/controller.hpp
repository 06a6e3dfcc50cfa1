// The onboard controller's logic, without DDS (one thread at a time: the node serialises calls).
//
// * Path: rebuilt exactly from the control points of mission/path; a new path id restarts the VTP.
// * VTP: s(t) = s0 + v_d (t - t0) evaluated at the stamp of each state (states and /clock share one
//   time base). Without an episode, the first state after a path starts it at the nearest point;
//   an EpisodeStart restarts it at (s0, t_r) and states stamped before t_r are ignored.
// * Command: the kind of the parameters (irl, plos, nlgl, bs, npfg) through control::Controller,
//   around the feed-forward of the parameters (paper or wind-aware, from the state's wind); a
//   non-finite command is replaced by the safe command, one outside the box is clamped and counted
//   (never sent outside the box).
// * IRL samples (irl kind): rho = integral of E + U integrated at the control rate (trapezoid on E,
//   U held over each step: zero-order hold), one sample per interval T, stamped with the policy
//   version and episode; an interval is dropped on a policy switch, a new episode, or a state gap.
//   learning::IrlSampler does the integral, the same class the offline trainer uses.
// * Policy updates: applied only if newer, basis known, size matching, all weights finite.
// * Safety: with a path and a state that is older than state_timeout, safe_command() gives
//   u_v = v_d clamped into the box, u_w = 0 (wings level, hold heading), flagged safe_mode.
//   No path or no state yet: no command at all.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "control/controller.hpp"
#include "control/cost.hpp"
#include "control/critic_basis.hpp"
#include "controller/controller_params.hpp"
#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/IrlSample.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/TrackingStatus.h"
#include "estimation/vehicle_estimate.hpp"
#include "learning/irl_sampler.hpp"
#include "learning/policy_file.hpp"
#include "path/vtp.hpp"

namespace curvetrack::controller {

// A learned policy as flown: the version and what defines V (the box comes from the mission).
struct PolicyDefinition {
  std::uint32_t version = 0;
  std::shared_ptr<const control::CriticBasis> basis;
  Eigen::VectorXd weights;
  control::CostWeights cost;
};

enum class PolicyDecision { kApplied, kDuplicate, kOlder, kUnknownBasis, kWrongSize, kNonFinite, kInvalidCost, kNotIrl };
const char* to_string(PolicyDecision d);

struct StepOutput {
  curvetrack_msgs::msg::ControlCommand command;
  curvetrack_msgs::msg::TrackingStatus tracking;
  bool has_tracking = true;  // false for the safe answer to an unusable state: nothing to report
  std::optional<curvetrack_msgs::msg::IrlSample> sample;
};

struct ControllerCounters {
  std::int64_t paths_applied = 0;
  std::int64_t rejected_paths = 0;
  std::int64_t policies_applied = 0;
  std::int64_t rejected_policies = 0;
  std::int64_t duplicate_policies = 0;
  std::int64_t rejected_states = 0;       // invalid stamp or non-finite fields
  std::int64_t rejected_episodes = 0;     // invalid stamp
  std::int64_t old_states = 0;            // not newer than the last, or before the episode start
  std::int64_t unusable_states = 0;       // estimator status INITIALIZING or FAILED: answered with the safe command
  std::int64_t states_without_path = 0;
  std::int64_t stale_state = 0;           // safe commands issued
  std::int64_t clipped_commands = 0;      // commands clamped into the box (a defect: should stay 0)
  std::int64_t nonfinite_commands = 0;
  std::int64_t dropped_intervals = 0;
  std::int64_t samples = 0;
  std::int64_t episodes = 0;
};

// Why the last sample was refused: the field and the reason (for the log and the DDS layer's count).
struct SampleRejection {
  std::string field;
  std::string why;
};

class OnboardController {
 public:
  // initial_policy: the policy file flown from the start (irl); without it the LQR initial
  // policy of params.basis for (v_d of the first path, Q, R) is used, version 0.
  explicit OnboardController(ControllerParams params, std::optional<learning::PolicyFile> initial_policy = std::nullopt);

  // "" when applied (or the same path id again), else why refused (counted).
  std::string set_path(const curvetrack_msgs::msg::Path& msg);
  // Checks and applies a policy; the reason text in *why.
  PolicyDecision offer_policy(const curvetrack_msgs::msg::Policy& msg, std::string* why = nullptr);
  // A new episode (duplicates of the current one are ignored). True if the last state processed is
  // already at or after t_r: call recompute() so the sim gets a command tagged with the new episode.
  // One with an invalid stamp is refused (rejected_episodes, last_rejection()).
  bool on_episode(const curvetrack_msgs::msg::EpisodeStart& msg);
  // The command for a state estimate, converted from its message at the node's boundary
  // (estimation/vehicle_state_message.hpp) (nullopt: no path, old, or before the episode start; or
  // refused, counted as rejected_states with last_rejection(): non-finite x, y or heading).
  std::optional<StepOutput> on_state(const estimation::VehicleEstimate& state);
  // Recomputes for the last state after an episode restart.
  std::optional<StepOutput> recompute();
  // The command for the newest state that arrived before the first path, once a path is known
  // (a lockstep sim is still waiting for it), unless it is older than state_timeout at now_ns
  // (nullopt: the clock has not started, nothing is stale). At most once per such state.
  std::optional<StepOutput> answer_unanswered(std::optional<std::int64_t> now_ns);
  // The safe command if a path is known, a state was seen and it is older than state_timeout.
  std::optional<curvetrack_msgs::msg::ControlCommand> safe_command(std::int64_t now_ns);

  bool has_path() const { return path_id_ != 0; }
  std::uint32_t path_id() const { return path_id_; }
  std::uint32_t episode() const { return episode_; }
  std::uint32_t policy_version() const { return policy_ ? policy_->version : 0; }
  const std::optional<PolicyDefinition>& policy() const { return policy_; }
  bool in_safe_mode() const { return safe_mode_; }
  const ControllerCounters& counters() const { return counters_; }
  const SampleRejection& last_rejection() const { return last_rejection_; }
  const ControllerParams& params() const { return params_; }

 private:
  std::optional<StepOutput> step(const estimation::VehicleEstimate& state, bool recomputing);
  void rebuild_controller();
  void restart_vtp(double s0, std::int64_t t0_ns);
  void close_interval(bool count_drop);
  curvetrack_msgs::msg::ControlCommand make_safe(std::int64_t now_ns, const char* label = "safe");

  bool reject(std::int64_t& counter, std::string field, std::string why);

  ControllerParams params_;
  control::CostWeights cost_;           // the LQR initial policy's cost
  control::CostWeights tracking_cost_;  // control/tracking's cost_rate, every kind
  std::optional<PolicyDefinition> policy_;
  bool initial_from_file_ = false;

  // Mission
  std::uint32_t path_id_ = 0;
  std::optional<path::Path> path_;
  double v_d_ = 0.0;
  InputBox box_;
  std::unique_ptr<control::Controller> law_;
  std::optional<path::VirtualTargetPoint> vtp_;
  std::int64_t vtp_t0_ns_ = 0;  // the VTP's start: it is evaluated at t - t0
  std::optional<path::ProgressTarget> progress_;  // vtp: progress (then vtp_ is unused)
  std::int64_t progress_stamp_ns_ = 0;            // the state the progress target last advanced to

  // Episode
  std::uint32_t episode_ = 0;
  bool have_episode_ = false;
  std::int64_t episode_stamp_ns_ = 0;
  std::optional<curvetrack_msgs::msg::EpisodeStart> pending_episode_;  // before the path arrived

  // Last state
  std::optional<estimation::VehicleEstimate> unanswered_;  // newest state seen without a path
  bool have_state_ = false;
  std::int64_t last_stamp_ns_ = 0;
  estimation::VehicleEstimate last_state_;
  bool safe_mode_ = false;

  // IRL samples: the one integrator of rho (learning/irl_sampler.hpp), shared with the offline trainer.
  learning::IrlSampler sampler_;
  std::uint64_t sequence_ = 0;

  ControllerCounters counters_;
  SampleRejection last_rejection_;
};

}  // namespace curvetrack::controller
