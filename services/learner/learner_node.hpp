// The learner's DDS wiring around its TrainingSupervisor (learner/training_supervisor.hpp): callbacks
// feed it, one loop thread ticks it and performs its actions (publish, checkpoint, resets).
//   per vehicle NS in `vehicles`: in NS/learning/samples, NS/mission/path, NS/sim/episode;
//                                 out NS/learning/policy (latched, the one shared policy), NS/sim/command
//   /learner/status (progress), diagnostics
#pragma once

// Eigen before Fast DDS headers (their macros break Eigen's 2-vector constructor otherwise).
#include "learner/learner.hpp"

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/IrlSample.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/SimCommand.h"
#include "dds/node.hpp"
#include "learner/training_supervisor.hpp"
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
  // Performs one of the supervisor's actions; a failure to write the final policy sets exit_code to 1.
  void perform(const TrainingAction& action, int& exit_code);
  // The log line of a learner that has no mission path yet: which topics, how many writers matched.
  void note_waiting_for_path(double waited) const;

  dds::Node& node_;
  LearnerParams params_;
  service::Diagnostics diagnostics_;

  std::mutex mutex_;  // guards supervisor_ (callbacks feed it, the loop ticks it)
  std::condition_variable wake_;
  TrainingSupervisor supervisor_;

  std::map<std::string, VehicleIo> io_;
  std::unique_ptr<dds::Publisher<curvetrack_msgs::msg::LearnerStatus>> status_pub_;
};

}  // namespace curvetrack::learner
