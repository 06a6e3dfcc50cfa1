#include "learner/learner_node.hpp"

#include <cstdio>
#include <sstream>
#include <thread>

#include "dds/sample_checks.hpp"
#include "dds/shutdown.hpp"
#include "service/log.hpp"

namespace curvetrack::learner {

namespace msg = curvetrack_msgs::msg;

LearnerNode::LearnerNode(dds::Node& node, LearnerParams params, std::optional<Checkpoint> resume, std::optional<learning::PolicyFile> initial)
    : node_(node),
      params_(params),
      resume_(std::move(resume)),
      initial_(std::move(initial)),
      learner_(params),
      scheduler_(params.starts, params.episode_duration, params.cut_radius, params.seed, params.reset_retry,
                 resume_ ? resume_->next_episode : 1),
      diagnostics_(node, "learner"),
      probe_(params.probe)
{
  scheduler_.set_air(params.episode_air);
  // Fixed starts: the episodes of several vehicles are those the first would fly alone, dealt out
  // (one vehicle: its own sequence, as before).
  if (params_.training && params_.fixed_starts) scheduler_.share_starts(params_.vehicles.front());
  status_pub_ = node_.create_publisher<msg::LearnerStatus>("/learner/status", dds::QosPreset::reliable(10));
  for (const std::string& v : params_.vehicles) {
    VehicleIo& io = io_[v];
    io.policy_pub = node_.create_publisher<msg::Policy>(v + "/learning/policy", dds::QosPreset::latched());
    io.command_pub = node_.create_publisher<msg::SimCommand>(v + "/sim/command", dds::QosPreset::reliable(10));
    io.path_sub = node_.create_subscription<msg::Path>(v + "/mission/path", dds::QosPreset::latched(), [this, v](const msg::Path& m, const dds::MessageInfo&) {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::string why = scheduler_.set_path(v, m);
      if (!why.empty()) {
        service::log::warn() << v << "/mission/path refused: " << why;
        diagnostics_.increment("rejected_paths");
        return;
      }
      if (!first_path_) first_path_ = m;
      wake_.notify_all();
    });
    io.episode_sub = node_.create_subscription<msg::EpisodeStart>(
        v + "/sim/episode", dds::QosPreset::latched(), [this, v](const msg::EpisodeStart& m, const dds::MessageInfo&) {
          if (!dds::accept_stamp(node_, v + "/sim/episode", "header.stamp", m.header().stamp())) return;
          std::lock_guard<std::mutex> lock(mutex_);
          scheduler_.on_episode_start(m);
        });
    io.sample_sub = node_.create_subscription<msg::IrlSample>(
        v + "/learning/samples", dds::QosPreset::samples(),
        [this, v](const msg::IrlSample& m, const dds::MessageInfo&) {
          // Checked here: the samples are used later, on the learner's own thread.
          if (!dds::accept_stamp(node_, v + "/learning/samples", "header.stamp", m.header().stamp())) return;
          std::lock_guard<std::mutex> lock(mutex_);
          samples_.emplace_back(v, m);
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

void LearnerNode::publish_policy()
{
  const msg::Policy p = learner_.policy_message();
  for (auto& [name, io] : io_) io.policy_pub->publish(p);
}

double LearnerNode::eta() const
{
  const int done_here = learner_.iteration() - iteration_at_start_;
  if (done_here <= 0) return -1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
  return elapsed / done_here * std::max(0, params_.max_iterations - learner_.iteration());
}

void LearnerNode::publish_status(const std::string& phase)
{
  status_pub_->publish(learner_.status(phase, eta()));
  diagnostics_.counter("samples_received") = static_cast<int64_t>(learner_.samples_received());
  diagnostics_.counter("samples_dropped") = static_cast<int64_t>(learner_.samples_dropped());
  diagnostics_.counter("iteration") = learner_.iteration();
  diagnostics_.counter("policy_version") = learner_.version();
  diagnostics_.counter("refused_batches") = static_cast<int64_t>(refused_batches_);
  diagnostics_.counter("episodes") = static_cast<int64_t>(scheduler_.episodes_started());
  diagnostics_.counter("episodes_cut") = static_cast<int64_t>(scheduler_.episodes_cut());
}

void LearnerNode::write_checkpoint()
{
  if (params_.checkpoint_file.empty()) return;
  try {
    save_checkpoint(learner_.checkpoint(scheduler_.next_episode()), params_.checkpoint_file);
  } catch (const std::exception& e) {
    service::log::error() << "checkpoint failed: " << e.what();
    diagnostics_.increment("checkpoint_failures");
  }
}

void LearnerNode::await_switch()
{
  // fixed_starts: no new episode for a vehicle until a sample shows its controller flying the
  // version just published; the first such sample restarts the starts (see on_switch_seen). The
  // batches, hence the weights, are the same run after run, for any number of vehicles.
  if (!(params_.training && params_.fixed_starts)) return;
  awaiting_version_ = learner_.version();
  awaiting_vehicles_ = std::set<std::string>(params_.vehicles.begin(), params_.vehicles.end());
  sequence_started_ = false;
  // What waited for earlier episodes belongs to the version just replaced: dropped (and counted).
  for (const auto& [episode, p] : pending_)
    for (const msg::IrlSample& s : p.samples) learner_.add_sample(s);
  pending_.clear();
  release_next_ = 0;
  scheduler_.hold(true);
}

void LearnerNode::start_sequence()
{
  // The episodes from here on are the sequence of starts: learnt from in episode order.
  first_training_episode_ = std::max(first_training_episode_, scheduler_.next_episode());
  learner_.set_first_episode(scheduler_.next_episode());
  pending_.clear();
  release_next_ = scheduler_.next_episode();
  scheduler_.restart_starts();
}

void LearnerNode::on_switch_seen(const std::string& vehicle)
{
  if (awaiting_vehicles_.erase(vehicle) == 0) return;
  if (!sequence_started_) {
    sequence_started_ = true;
    start_sequence();
  }
  scheduler_.hold(vehicle, false);
  if (awaiting_vehicles_.empty()) awaiting_version_ = 0;
}

void LearnerNode::offer(const msg::IrlSample& sample, bool ended)
{
  if (release_next_ == 0 || sample.episode() < release_next_) {
    learner_.add_sample(sample);  // an earlier sequence (dropped), or the tail of a released episode
    return;
  }
  PendingEpisode& p = pending_[sample.episode()];
  p.samples.push_back(sample);
  if (ended) p.complete = true;
  release();
}

void LearnerNode::release()
{
  while (!learner_.batch_ready()) {
    auto it = pending_.find(release_next_);
    if (it == pending_.end() || !it->second.complete) {
      // Given up without an end (a new path): nothing more of it comes, the next one is learnt from.
      const bool given_up = release_next_ < scheduler_.next_episode() && !scheduler_.in_flight(release_next_);
      if (!given_up) {
        if (it == pending_.end()) return;
        // The current episode: its samples go on at once, the rest of it follows them.
        std::vector<msg::IrlSample>& samples = it->second.samples;
        std::size_t used = 0;
        while (used < samples.size() && !learner_.batch_ready()) learner_.add_sample(samples[used++]);
        samples.erase(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(used));
        return;
      }
    }
    if (it != pending_.end()) {
      for (const msg::IrlSample& s : it->second.samples) {
        if (learner_.batch_ready()) break;
        learner_.add_sample(s);
      }
      pending_.erase(it);
    }
    ++release_next_;
  }
}

void LearnerNode::start_probe()
{
  probing_ = true;
  scheduler_.set_episode_duration(params_.probe.duration);
  service::log::info() << "probing the initial policy (version " << learner_.version() << ") on "
                       << params_.probe.episodes << " episodes of " << params_.probe.duration << " s";
}

void LearnerNode::end_probe()
{
  probing_ = false;
  const ProbeResult& r = probe_.result();
  service::log::info() << "probe: the initial policy " << r.describe() << " (|y_e| < " << params_.probe.y_tolerance
                       << " m for the last " << params_.probe.hold << " s)";
  diagnostics_.counter("probe_episodes") = r.probed;
  diagnostics_.counter("probe_converged") = r.converged;
  diagnostics_.counter("probe_bounded") = r.bounded;
  if (r.converged < r.probed) diagnostics_.set_status(service::Level::kWarn, "initial policy not admissible from every probed start");
  // Training proper: its own episodes (probe episodes still in flight end now) from the first
  // start of the seeded sequence, as without a probe.
  scheduler_.set_episode_duration(params_.episode_duration);
  if (params_.fixed_starts) {
    start_sequence();
  } else {
    first_training_episode_ = scheduler_.next_episode();
    scheduler_.restart_starts();
  }
}

void LearnerNode::note_waiting_for_path() const
{
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
  std::ostringstream line;
  line << "waiting for a mission path";
  if (waited >= 1.0) line << " (" << static_cast<int>(waited) << " s)";
  line << " on";
  for (const auto& [vehicle, io] : io_)
    line << " " << io.path_sub->topic_name() << " (" << io.path_sub->matched_count() << " writers matched)";
  service::log::info(line.str());
}

int LearnerNode::run()
{
  started_at_ = std::chrono::steady_clock::now();
  auto last_status = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  std::string phase = "waiting";
  int exit_code = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  auto next_waiting_note = std::chrono::steady_clock::now();
  while (!dds::Shutdown::requested()) {
    wake_.wait_for(lock, std::chrono::milliseconds(20));
    if (dds::Shutdown::requested()) break;
    if (!learner_.started()) {
      if (!first_path_) {
        if (std::chrono::steady_clock::now() >= next_waiting_note) {
          note_waiting_for_path();
          next_waiting_note += std::chrono::seconds(5);
        }
        continue;
      }
      const InputBox box{first_path_->box().v_min(), first_path_->box().v_max(), first_path_->box().w_max()};
      try {
        learner_.start(first_path_->v_d(), box, resume_, initial_);
      } catch (const std::exception& e) {
        service::log::error(e.what());
        return service::kExitBadInput;
      }
      iteration_at_start_ = learner_.iteration();
      started_at_ = std::chrono::steady_clock::now();
      service::log::info() << (resume_ ? "resumed from " + params_.checkpoint_file + " at" : std::string("starting at"))
                           << " iteration " << learner_.iteration() << ", policy version " << learner_.version() << " ("
                           << learner_.basis().name() << ", rule " << learning::to_string(params_.rule) << ", batch "
                           << params_.batch_size << ")";
      write_checkpoint();
      publish_policy();
      await_switch();
      phase = "collecting";
      if (params_.training && params_.probe.episodes > 0 && learner_.iteration() == 0) {
        start_probe();
        phase = "probing";
        publish_status(phase);
      }
    }
    // Samples: the episode bookkeeping sees every one; the learner keeps the on-policy ones. A full
    // batch is evaluated before the next sample is offered, so which samples enter a batch depends
    // only on their order, not on how many were queued at once (a replayed burst would otherwise
    // have its next-version samples dropped as off-policy before the update that makes them current).
    for (;;) {
      while (!samples_.empty() && !learner_.batch_ready()) {
        auto [vehicle, sample] = samples_.front();
        samples_.pop_front();
        if (params_.training) {
          // A controller flies the new version: its vehicle's episodes start now (the sequence's
          // first start for the first vehicle).
          if (awaiting_version_ != 0 && sample.policy_version() == awaiting_version_) on_switch_seen(vehicle);
          const bool active = scheduler_.active_episode(vehicle) == sample.episode();
          const std::uint64_t cut_before = scheduler_.episodes_cut();
          const bool ended = scheduler_.on_sample(vehicle, sample);
          if (probing_) {
            if (active) probe_.add(vehicle, sample);
            if (ended) probe_.finish(vehicle, sample.episode(), scheduler_.episodes_cut() > cut_before);
            if (probe_.done()) {
              end_probe();
              phase = "collecting";
              publish_status(phase);
            }
            continue;
          }
          if (sample.episode() < first_training_episode_) continue;  // flown during the probe
          if (params_.fixed_starts) {
            offer(sample, ended);
            continue;
          }
        }
        learner_.add_sample(sample);
      }
      if (params_.training && params_.fixed_starts && !probing_ && !learner_.batch_ready()) release();
      if (!learner_.batch_ready()) break;
      phase = "updating";
      const UpdateOutcome o = learner_.update();
      if (!o.accepted) {
        ++refused_batches_;
        service::log::warn() << "batch refused (" << o.reason << "), condition " << o.condition;
        continue;
      }
      char line[512];
      std::snprintf(
          line, sizeof line,
          "iteration %d version %u ||dW|| = %.6g samples %zu (total %llu) condition %.3g residual %.3g ETA %.1f s",
          learner_.iteration(), learner_.version(), o.delta, o.samples,
          static_cast<unsigned long long>(learner_.samples_received()), o.condition, o.residual, eta());
      std::string guard;
      if (o.verdict) {
        char g[320];
        std::snprintf(
            g, sizeof g,
            "; batch of version %u %s (cost %.4g per sample, tracking %.4g /s over %zu samples)%s%s, next step %.3g",
            learner_.version() - 1, learning::to_string(*o.verdict), o.score.cost, o.score.tracking_rate,
            o.score.tracking_samples, o.reason.empty() ? "" : ": ", o.reason.c_str(), o.step);
        guard = g;
      }
      // Checkpoint before publishing: a restarted learner never republishes a version older than
      // one a controller already flies (it would reject it and every later sample would be dropped).
      write_checkpoint();
      publish_policy();
      await_switch();
      service::log::info(std::string(line) + guard);
      publish_status(phase);
      phase = "collecting";
    }
    if (learner_.done()) {
      phase = learner_.converged() ? "converged" : "stopped";
      if (learner_.failed()) exit_code = 1;
      if (params_.exit_when_done) break;
    }
    if (params_.training && !learner_.done()) {
      for (const msg::SimCommand& c : scheduler_.due(std::chrono::steady_clock::now())) {
        auto it = io_.find(c.vehicle());
        if (it != io_.end()) it->second.command_pub->publish(c);
      }
    }
    if (std::chrono::steady_clock::now() - last_status >= std::chrono::seconds(1)) {
      publish_status(phase);
      last_status = std::chrono::steady_clock::now();
    }
  }
  if (learner_.started()) {
    publish_status(phase == "waiting" || phase == "collecting" || phase == "updating" ? "stopped" : phase);
    if (!params_.output_policy.empty() && (learner_.done() || learner_.iteration() > 0)) {
      try {
        std::ostringstream comment;
        comment << "curvetrack-learner: " << learning::to_string(params_.rule) << ", " << learner_.iteration() << " iterations, "
                << (learner_.converged() ? "converged" : "not converged");
        learning::save_policy_file(learner_.policy_file(), params_.output_policy, comment.str());
        service::log::info() << "wrote " << params_.output_policy;
      } catch (const std::exception& e) {
        service::log::error() << "cannot write the policy: " << e.what();
        exit_code = 1;
      }
    }
    service::log::info() << "done: " << phase << " at iteration " << learner_.iteration() << ", version "
                         << learner_.version();
  }
  // Let reliable readers get the last status and policy before the participant goes.
  lock.unlock();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return exit_code;
}

}  // namespace curvetrack::learner
