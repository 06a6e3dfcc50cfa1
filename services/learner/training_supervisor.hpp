// The learner's supervisor, without DDS: what the learner does when, as a state machine the node
// feeds (paths, episode starts, samples, ticks) and whose actions the node performs (publish the
// policy or the status, write the checkpoint, send sim/command resets, ...).
//
// Phases (LearnerStatus.phase):
//   waiting     no mission path yet (a ReportWaiting every 5 s); the first usable path starts the
//               learner: the checkpoint (resume), else the initial policy file, else LQR, published
//               as the current version (an unusable checkpoint or policy: abort with exit code 2).
//   probing     training with probe.episodes > 0 at iteration 0: the initial policy flies the
//               admissibility probe's episodes (learner/admissibility_probe.hpp); not learnt from.
//   collecting  samples are batched (PolicyLearner: on-policy, inside the compact set).
//   updating    a full batch is evaluated; accepted: checkpoint, then the new version, then back to
//               collecting; refused: counted, the phase stays (after max_refused in a row: stopped).
//   converged   ||dW|| < tolerance;  stopped  max_iterations, or max_refused refused batches in a
//               row (a failure: exit code 1). With exit_when_done the run then ends.
// A full batch is evaluated before the next queued sample is offered, so which samples enter a
// batch depends on their order only, not on how many were queued at once.
//
// Training (params.training): episodes through the EpisodeScheduler (resets due each tick while not
// done). fixed_starts: after each published version no vehicle starts a new episode until one of
// its samples shows the new version flown; the first such sample restarts the sequence of starts,
// and the samples reach the learner in episode order (later episodes wait for earlier ones), so
// the batches, hence the weights, are the same run after run for any number of vehicles.
//
// Not thread-safe: the node calls it under one mutex. Time comes from the `now` given at
// construction (the steady clock by default): the scheduler's reset retries, the ETA, the 1 s
// status period and the waiting note.
#pragma once

// Eigen first (learner.hpp): the Fast DDS headers' macros break Eigen's 2-vector constructor otherwise.
#include "learner/learner.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/SimCommand.h"
#include "learner/admissibility_probe.hpp"
#include "learner/checkpoint.hpp"
#include "learner/episode_scheduler.hpp"
#include "learner/flight_sample.hpp"
#include "learner/learner_params.hpp"
#include "learning/policy_file.hpp"

namespace curvetrack::learner {

enum class TrainingPhase : std::uint8_t { kWaiting, kProbing, kCollecting, kUpdating, kConverged, kStopped };
// The LearnerStatus.phase text: "waiting", "probing", "collecting", "updating", "converged", "stopped".
const char* to_string(TrainingPhase phase);

// What the node is to do, in the order given.
struct WriteCheckpoint {  // before the policy it saves is published
  Checkpoint checkpoint;
  std::string file;
};
struct PublishPolicy {  // on every vehicle's learning/policy
  curvetrack_msgs::msg::Policy policy;
};
struct PublishStatus {  // /learner/status; the node's diagnostics counters follow the supervisor's
  curvetrack_msgs::msg::LearnerStatus status;
};
struct SendCommand {  // on the sim/command of command.vehicle()
  curvetrack_msgs::msg::SimCommand command;
};
struct ReportProbe {  // the admissibility probe is over: its figures for the diagnostics
  ProbeResult result;
};
struct ReportWaiting {  // still no mission path, `waited` seconds after the first tick
  double waited = 0.0;
};
struct WritePolicy {  // the final policy (output_policy)
  learning::PolicyFile policy;
  std::string file;
  std::string comment;
};
using TrainingAction =
    std::variant<WriteCheckpoint, PublishPolicy, PublishStatus, SendCommand, ReportProbe, ReportWaiting, WritePolicy>;

struct TickResult {
  std::vector<TrainingAction> actions;
  bool stop = false;         // done with exit_when_done: the run ends (then finish())
  std::optional<int> abort;  // the learner cannot start: exit at once with this code (no finish())
};

class TrainingSupervisor {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;

  TrainingSupervisor(LearnerParams params, std::optional<Checkpoint> resume,
                     std::optional<learning::PolicyFile> initial, Now now = Clock::now);

  // Events (any time). on_path: "" if usable, else why it was refused (to be counted).
  std::string on_path(const std::string& vehicle, const curvetrack_msgs::msg::Path& path);
  void on_episode_start(const curvetrack_msgs::msg::EpisodeStart& start);
  void on_sample(const std::string& vehicle, const FlightSample& sample);  // queued
  // The loop's turn: starts the learner once a path is known, processes the queued samples,
  // updates, sends the resets due, and the status every second.
  TickResult tick();
  // The run is over (stopped, or shutdown): the last status and the final policy. Nothing before
  // the learner started.
  std::vector<TrainingAction> finish();

  TrainingPhase phase() const { return phase_; }
  bool started() const { return learner_.started(); }
  int exit_code() const { return exit_code_; }  // 1 once the learner failed (max_refused)
  std::uint64_t refused_batches() const { return refused_batches_; }
  std::size_t queued_samples() const { return samples_.size(); }
  const PolicyLearner& learner() const { return learner_; }
  const EpisodeScheduler& scheduler() const { return scheduler_; }

 private:
  void start(TickResult& r);
  void update(TickResult& r);
  void process_samples();  // until the queue is empty or a batch is full
  double eta() const;
  void write_checkpoint(std::vector<TrainingAction>& actions) const;
  void publish_policy(std::vector<TrainingAction>& actions) const;
  void publish_status(std::vector<TrainingAction>& actions, TrainingPhase phase) const;
  // The training's first step: the admissibility probe of the initial policy (iteration 0 only).
  void start_probe();
  void end_probe(TickResult& r);
  void await_switch();
  // fixed_starts: a vehicle's sample showing the awaited version releases that vehicle; the first
  // one also starts the version's sequence of starts.
  void on_switch_seen(const std::string& vehicle);
  void start_sequence();
  // fixed_starts: samples reach the learner in episode order (the order one vehicle flies them), so
  // the batch does not depend on how the vehicles' samples interleave; later episodes wait here.
  void offer(const FlightSample& sample, bool ended);
  void release();

  LearnerParams params_;
  std::optional<Checkpoint> resume_;
  std::optional<learning::PolicyFile> initial_;
  Now now_;
  PolicyLearner learner_;
  EpisodeScheduler scheduler_;
  AdmissibilityProbe probe_;

  TrainingPhase phase_ = TrainingPhase::kWaiting;
  int exit_code_ = 0;
  std::deque<std::pair<std::string, FlightSample>> samples_;
  std::optional<curvetrack_msgs::msg::Path> first_path_;
  std::optional<Clock::time_point> first_tick_;
  Clock::time_point next_waiting_note_{};
  Clock::time_point last_status_{};
  Clock::time_point started_at_{};
  int iteration_at_start_ = 0;
  std::uint64_t refused_batches_ = 0;
  bool probing_ = false;
  std::uint32_t first_training_episode_ = 0;  // samples of earlier (probe) episodes are not learnt from
  std::uint32_t awaiting_version_ = 0;        // fixed_starts: published, not yet seen flown
  std::set<std::string> awaiting_vehicles_;   // fixed_starts: not yet seen flying awaiting_version_
  bool sequence_started_ = false;             // the awaited version's starts have begun
  struct PendingEpisode {
    std::vector<FlightSample> samples;
    bool complete = false;
  };
  std::map<std::uint32_t, PendingEpisode> pending_;  // fixed_starts: episodes waiting for earlier ones
  std::uint32_t release_next_ = 0;                   // the episode whose samples go to the learner now (0: none)
};

}  // namespace curvetrack::learner
