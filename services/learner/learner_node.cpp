#include "learner/learner_node.hpp"

#include <sstream>
#include <thread>
#include <type_traits>

#include "dds/sample_checks.hpp"
#include "dds/shutdown.hpp"
#include "learner/learner_messages.hpp"
#include "service/log.hpp"

namespace curvetrack::learner {

namespace msg = curvetrack_msgs::msg;
constexpr dds::topics::Service kSelf = dds::topics::Service::kLearner;

LearnerNode::LearnerNode(dds::Node& node, LearnerParams params, std::optional<Checkpoint> resume,
                         std::optional<learning::PolicyFile> initial)
    : node_(node),
      params_(params),
      diagnostics_(node, "learner"),
      supervisor_(std::move(params), std::move(resume), std::move(initial))
{
  status_pub_ = node_.create_publisher(dds::topics::kLearnerStatus, kSelf);
  for (const std::string& v : params_.vehicles) {
    VehicleIo& io = io_[v];
    io.policy_pub = node_.create_publisher(dds::topics::kPolicy, kSelf, v);
    io.command_pub = node_.create_publisher(dds::topics::kSimCommand, kSelf, v);
    io.path_sub =
        node_.create_subscription(dds::topics::kPath, kSelf, v, [this, v](const msg::Path& m, const dds::MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          const std::string why = supervisor_.on_path(v, m);
          if (!why.empty()) {
            service::log::warn() << v << "/mission/path refused: " << why;
            diagnostics_.increment("rejected_paths");
            return;
          }
          wake_.notify_all();
        });
    io.episode_sub = node_.create_subscription(
        dds::topics::kEpisode, kSelf, v, [this, v](const msg::EpisodeStart& m, const dds::MessageInfo&) {
          if (!dds::accept_stamp(node_, v + "/sim/episode", "header.stamp", m.header().stamp())) return;
          std::lock_guard<std::mutex> lock(mutex_);
          supervisor_.on_episode_start(m);
        });
    io.sample_sub = node_.create_subscription(
        dds::topics::kSamples, kSelf, v, [this, v](const msg::IrlSample& m, const dds::MessageInfo&) {
          // Checked here: the samples are used later, on the learner's own thread.
          if (!dds::accept_stamp(node_, v + "/learning/samples", "header.stamp", m.header().stamp())) return;
          std::lock_guard<std::mutex> lock(mutex_);
          supervisor_.on_sample(v, from_msg(m));
          wake_.notify_all();
        });
  }
}

LearnerNode::~LearnerNode()
{
  for (auto& [name, io] : io_) {
    io.sample_sub.reset();
    io.episode_sub.reset();
    io.path_sub.reset();
  }
}

void LearnerNode::note_waiting_for_path(double waited) const
{
  std::ostringstream line;
  line << "waiting for a mission path";
  if (waited >= 1.0) line << " (" << static_cast<int>(waited) << " s)";
  line << " on";
  for (const auto& [vehicle, io] : io_)
    line << " " << io.path_sub->topic_name() << " (" << io.path_sub->matched_count() << " writers matched)";
  service::log::info(line.str());
}

void LearnerNode::perform(const TrainingAction& action, int& exit_code)
{
  std::visit(
      [&](const auto& a) {
        using A = std::decay_t<decltype(a)>;
        if constexpr (std::is_same_v<A, WriteCheckpoint>) {
          try {
            save_checkpoint(a.checkpoint, a.file);
          } catch (const std::exception& e) {
            service::log::error() << "checkpoint failed: " << e.what();
            diagnostics_.increment("checkpoint_failures");
          }
        } else if constexpr (std::is_same_v<A, PublishPolicy>) {
          for (auto& [name, io] : io_) io.policy_pub->publish(a.policy);
        } else if constexpr (std::is_same_v<A, PublishStatus>) {
          status_pub_->publish(a.status);
          const PolicyLearner& l = supervisor_.learner();
          diagnostics_.counter("samples_received") = static_cast<int64_t>(l.samples_received());
          diagnostics_.counter("samples_dropped") = static_cast<int64_t>(l.samples_dropped());
          diagnostics_.counter("iteration") = l.iteration();
          diagnostics_.counter("policy_version") = l.version();
          diagnostics_.counter("refused_batches") = static_cast<int64_t>(supervisor_.refused_batches());
          diagnostics_.counter("episodes") = static_cast<int64_t>(supervisor_.scheduler().episodes_started());
          diagnostics_.counter("episodes_cut") = static_cast<int64_t>(supervisor_.scheduler().episodes_cut());
        } else if constexpr (std::is_same_v<A, SendCommand>) {
          auto it = io_.find(a.command.vehicle());
          if (it != io_.end()) it->second.command_pub->publish(a.command);
        } else if constexpr (std::is_same_v<A, ReportProbe>) {
          diagnostics_.counter("probe_episodes") = a.result.probed;
          diagnostics_.counter("probe_converged") = a.result.converged;
          diagnostics_.counter("probe_bounded") = a.result.bounded;
          if (a.result.converged < a.result.probed)
            diagnostics_.set_status(service::Level::kWarn, "initial policy not admissible from every probed start");
        } else if constexpr (std::is_same_v<A, ReportWaiting>) {
          note_waiting_for_path(a.waited);
        } else if constexpr (std::is_same_v<A, WritePolicy>) {
          try {
            learning::save_policy_file(a.policy, a.file, a.comment);
            service::log::info() << "wrote " << a.file;
          } catch (const std::exception& e) {
            service::log::error() << "cannot write the policy: " << e.what();
            exit_code = 1;
          }
        }
      },
      action);
}

int LearnerNode::run()
{
  int exit_code = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!dds::Shutdown::requested()) {
    wake_.wait_for(lock, std::chrono::milliseconds(20));
    if (dds::Shutdown::requested()) break;
    const TickResult r = supervisor_.tick();
    if (r.abort) return *r.abort;
    for (const TrainingAction& a : r.actions) perform(a, exit_code);
    if (r.stop) break;
  }
  exit_code = std::max(exit_code, supervisor_.exit_code());
  if (supervisor_.started()) {
    for (const TrainingAction& a : supervisor_.finish()) perform(a, exit_code);
    service::log::info() << "done: " << to_string(supervisor_.phase()) << " at iteration "
                         << supervisor_.learner().iteration() << ", version " << supervisor_.learner().version();
  }
  // Let reliable readers get the last status and policy before the participant goes.
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return exit_code;
}

}  // namespace curvetrack::learner
