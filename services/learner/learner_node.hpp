// The learner's DDS wiring. Callbacks only queue; one loop thread evaluates, publishes, checkpoints.
//   per vehicle NS in `vehicles`: in NS/learning/samples, NS/mission/path, NS/sim/episode;
//                                 out NS/learning/policy (latched, the one shared policy), NS/sim/command
//   /learner/status (progress), diagnostics
#pragma once

// Eigen before Fast DDS headers (their macros break Eigen's 2-vector constructor otherwise).
#include "learner/learner.hpp"

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/IrlSample.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/SimCommand.h"
#include "dds/node.hpp"
#include "learner/admissibility_probe.hpp"
#include "learner/episode_scheduler.hpp"
#include "service/diagnostics.hpp"

namespace curvetrack::learner {

class LearnerNode {
 public:
  LearnerNode(dds::Node& node, LearnerParams params, std::optional<Checkpoint> resume, std::optional<learning::PolicyFile> initial);
  ~LearnerNode();
  // Until shutdown, or until done when exit_when_done. Returns the process exit code.
  int run();

 private:
  struct VehicleIo {
    std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::Policy>> policy_pub;
    std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::SimCommand>> command_pub;
    std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::IrlSample>> sample_sub;
    std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::Path>> path_sub;
    std::unique_ptr<dds::Subscription<curvetrack_msgs::msg::EpisodeStart>> episode_sub;
  };
  void publish_policy();
  // The log line of a learner that has no mission path yet: which topics, how many writers matched.
  void note_waiting_for_path() const;
  void publish_status(const std::string& phase);
  void write_checkpoint();
  double eta() const;
  // The training's first step: the admissibility probe of the initial policy (iteration 0 only).
  void start_probe();
  void end_probe();
  void await_switch();
  // fixed_starts: a vehicle's sample showing the awaited version releases that vehicle; the first
  // one also starts the version's sequence of starts.
  void on_switch_seen(const std::string& vehicle);
  void start_sequence();
  // fixed_starts: samples reach the learner in episode order (the order one vehicle flies them), so
  // the batch does not depend on how the vehicles' samples interleave; later episodes wait here.
  void offer(const curvetrack_msgs::msg::IrlSample& sample, bool ended);
  void release();

  dds::Node& node_;
  LearnerParams params_;
  std::optional<Checkpoint> resume_;
  std::optional<learning::PolicyFile> initial_;
  PolicyLearner learner_;
  EpisodeScheduler scheduler_;
  service::Diagnostics diagnostics_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::string, curvetrack_msgs::msg::IrlSample>> samples_;
  std::optional<curvetrack_msgs::msg::Path> first_path_;

  std::map<std::string, VehicleIo> io_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::LearnerStatus>> status_pub_;
  std::chrono::steady_clock::time_point started_at_;
  int iteration_at_start_ = 0;
  std::uint64_t refused_batches_ = 0;
  AdmissibilityProbe probe_;
  bool probing_ = false;
  std::uint32_t first_training_episode_ = 0;  // samples of earlier (probe) episodes are not learnt from
  std::uint32_t awaiting_version_ = 0;        // fixed_starts: published, not yet seen flown
  std::set<std::string> awaiting_vehicles_;   // fixed_starts: not yet seen flying awaiting_version_
  bool sequence_started_ = false;             // the awaited version's starts have begun
  struct PendingEpisode {
    std::vector<curvetrack_msgs::msg::IrlSample> samples;
    bool complete = false;
  };
  std::map<std::uint32_t, PendingEpisode> pending_;  // fixed_starts: episodes waiting for earlier ones
  std::uint32_t release_next_ = 0;                   // the episode whose samples go to the learner now (0: none)
};

}  // namespace curvetrack::learner
