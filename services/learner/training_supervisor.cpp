#include "learner/training_supervisor.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>

#include "service/log.hpp"

namespace curvetrack::learner {

namespace msg = curvetrack_msgs::msg;

const char* to_string(TrainingPhase phase)
{
  switch (phase) {
    case TrainingPhase::kWaiting:
      return "waiting";
    case TrainingPhase::kProbing:
      return "probing";
    case TrainingPhase::kCollecting:
      return "collecting";
    case TrainingPhase::kUpdating:
      return "updating";
    case TrainingPhase::kConverged:
      return "converged";
    case TrainingPhase::kStopped:
      return "stopped";
  }
  return "unknown";
}

TrainingSupervisor::TrainingSupervisor(LearnerParams params, std::optional<Checkpoint> resume,
                                       std::optional<learning::PolicyFile> initial, Now now)
    : params_(std::move(params)),
      resume_(std::move(resume)),
      initial_(std::move(initial)),
      now_(std::move(now)),
      learner_(params_),
      scheduler_(params_.starts, params_.episode_duration, params_.cut_radius, params_.seed, params_.reset_retry,
                 resume_ ? resume_->next_episode : 1),
      probe_(params_.probe)
{
  scheduler_.set_air(params_.episode_air);
  // Fixed starts: the episodes of several vehicles are those the first would fly alone, dealt out
  // (one vehicle: its own sequence, as before).
  if (params_.training && params_.fixed_starts) scheduler_.share_starts(params_.vehicles.front());
}

std::string TrainingSupervisor::on_path(const std::string& vehicle, const msg::Path& path)
{
  std::string why = scheduler_.set_path(vehicle, path);
  if (why.empty() && !first_path_) first_path_ = path;
  return why;
}

void TrainingSupervisor::on_episode_start(const msg::EpisodeStart& start) { scheduler_.on_episode_start(start); }

void TrainingSupervisor::on_sample(const std::string& vehicle, const FlightSample& sample)
{
  samples_.emplace_back(vehicle, sample);
}

double TrainingSupervisor::eta() const
{
  const int done_here = learner_.iteration() - iteration_at_start_;
  if (done_here <= 0) return -1.0;
  const double elapsed = std::chrono::duration<double>(now_() - started_at_).count();
  return elapsed / done_here * std::max(0, params_.max_iterations - learner_.iteration());
}

void TrainingSupervisor::write_checkpoint(std::vector<TrainingAction>& actions) const
{
  if (params_.checkpoint_file.empty()) return;
  actions.emplace_back(WriteCheckpoint{learner_.checkpoint(scheduler_.next_episode()), params_.checkpoint_file});
}

void TrainingSupervisor::publish_policy(std::vector<TrainingAction>& actions) const
{
  actions.emplace_back(PublishPolicy{learner_.policy_message()});
}

void TrainingSupervisor::publish_status(std::vector<TrainingAction>& actions, TrainingPhase phase) const
{
  actions.emplace_back(PublishStatus{learner_.status(to_string(phase), eta())});
}

void TrainingSupervisor::await_switch()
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
    for (const FlightSample& s : p.samples) learner_.add_sample(s);
  pending_.clear();
  release_next_ = 0;
  scheduler_.hold(true);
}

void TrainingSupervisor::start_sequence()
{
  // The episodes from here on are the sequence of starts: learnt from in episode order.
  first_training_episode_ = std::max(first_training_episode_, scheduler_.next_episode());
  learner_.set_first_episode(scheduler_.next_episode());
  pending_.clear();
  release_next_ = scheduler_.next_episode();
  scheduler_.restart_starts();
}

void TrainingSupervisor::on_switch_seen(const std::string& vehicle)
{
  if (awaiting_vehicles_.erase(vehicle) == 0) return;
  if (!sequence_started_) {
    sequence_started_ = true;
    start_sequence();
  }
  scheduler_.hold(vehicle, false);
  if (awaiting_vehicles_.empty()) awaiting_version_ = 0;
}

void TrainingSupervisor::offer(const FlightSample& sample, bool ended)
{
  if (release_next_ == 0 || sample.episode < release_next_) {
    learner_.add_sample(sample);  // an earlier sequence (dropped), or the tail of a released episode
    return;
  }
  PendingEpisode& p = pending_[sample.episode];
  p.samples.push_back(sample);
  if (ended) p.complete = true;
  release();
}

void TrainingSupervisor::release()
{
  while (!learner_.batch_ready()) {
    auto it = pending_.find(release_next_);
    if (it == pending_.end() || !it->second.complete) {
      // Given up without an end (a new path): nothing more of it comes, the next one is learnt from.
      const bool given_up = release_next_ < scheduler_.next_episode() && !scheduler_.in_flight(release_next_);
      if (!given_up) {
        if (it == pending_.end()) return;
        // The current episode: its samples go on at once, the rest of it follows them.
        std::vector<FlightSample>& samples = it->second.samples;
        std::size_t used = 0;
        while (used < samples.size() && !learner_.batch_ready()) learner_.add_sample(samples[used++]);
        samples.erase(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(used));
        return;
      }
    }
    if (it != pending_.end()) {
      for (const FlightSample& s : it->second.samples) {
        if (learner_.batch_ready()) break;
        learner_.add_sample(s);
      }
      pending_.erase(it);
    }
    ++release_next_;
  }
}

void TrainingSupervisor::start_probe()
{
  probing_ = true;
  scheduler_.set_episode_duration(params_.probe.duration);
  service::log::info() << "probing the initial policy (version " << learner_.version() << ") on "
                       << params_.probe.episodes << " episodes of " << params_.probe.duration << " s";
}

void TrainingSupervisor::end_probe(TickResult& r)
{
  probing_ = false;
  const ProbeResult& result = probe_.result();
  service::log::info() << "probe: the initial policy " << result.describe() << " (|y_e| < " << params_.probe.y_tolerance
                       << " m for the last " << params_.probe.hold << " s)";
  r.actions.emplace_back(ReportProbe{result});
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

void TrainingSupervisor::start(TickResult& r)
{
  const InputBox box{first_path_->box().v_min(), first_path_->box().v_max(), first_path_->box().w_max()};
  try {
    learner_.start(first_path_->v_d(), box, resume_, initial_);
  } catch (const std::exception& e) {
    service::log::error(e.what());
    r.abort = service::kExitBadInput;
    return;
  }
  iteration_at_start_ = learner_.iteration();
  started_at_ = now_();
  service::log::info() << (resume_ ? "resumed from " + params_.checkpoint_file + " at" : std::string("starting at"))
                       << " iteration " << learner_.iteration() << ", policy version " << learner_.version() << " ("
                       << learner_.basis().name() << ", rule " << learning::to_string(params_.rule) << ", batch "
                       << params_.batch_size << ")";
  write_checkpoint(r.actions);
  publish_policy(r.actions);
  await_switch();
  phase_ = TrainingPhase::kCollecting;
  if (params_.training && params_.probe.episodes > 0 && learner_.iteration() == 0) {
    start_probe();
    phase_ = TrainingPhase::kProbing;
    publish_status(r.actions, phase_);
  }
}

void TrainingSupervisor::update(TickResult& r)
{
  phase_ = TrainingPhase::kUpdating;
  const UpdateOutcome o = learner_.update();
  if (!o.accepted) {
    ++refused_batches_;
    service::log::warn() << "batch refused (" << o.reason << "), condition " << o.condition;
    return;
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
  write_checkpoint(r.actions);
  publish_policy(r.actions);
  await_switch();
  service::log::info(std::string(line) + guard);
  publish_status(r.actions, phase_);
  phase_ = TrainingPhase::kCollecting;
}

TickResult TrainingSupervisor::tick()
{
  TickResult r;
  if (!first_tick_) {
    first_tick_ = now_();
    next_waiting_note_ = *first_tick_;
    last_status_ = *first_tick_ - std::chrono::seconds(10);
  }
  if (!learner_.started()) {
    if (!first_path_) {
      const Clock::time_point now = now_();
      if (now >= next_waiting_note_) {
        r.actions.emplace_back(ReportWaiting{std::chrono::duration<double>(now - *first_tick_).count()});
        next_waiting_note_ += std::chrono::seconds(5);
      }
      return r;
    }
    start(r);
    if (r.abort) return r;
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
        if (awaiting_version_ != 0 && sample.irl.policy_version == awaiting_version_) on_switch_seen(vehicle);
        const bool active = scheduler_.active_episode(vehicle) == sample.episode;
        const std::uint64_t cut_before = scheduler_.episodes_cut();
        const bool ended = scheduler_.on_sample(vehicle, sample);
        if (probing_) {
          if (active) probe_.add(vehicle, sample);
          if (ended) probe_.finish(vehicle, sample.episode, scheduler_.episodes_cut() > cut_before);
          if (probe_.done()) {
            end_probe(r);
            phase_ = TrainingPhase::kCollecting;
            publish_status(r.actions, phase_);
          }
          continue;
        }
        if (sample.episode < first_training_episode_) continue;  // flown during the probe
        if (params_.fixed_starts) {
          offer(sample, ended);
          continue;
        }
      }
      learner_.add_sample(sample);
    }
    if (params_.training && params_.fixed_starts && !probing_ && !learner_.batch_ready()) release();
    if (!learner_.batch_ready()) break;
    update(r);
  }
  if (learner_.done()) {
    phase_ = learner_.converged() ? TrainingPhase::kConverged : TrainingPhase::kStopped;
    if (learner_.failed()) exit_code_ = 1;
    if (params_.exit_when_done) {
      r.stop = true;
      return r;
    }
  }
  if (params_.training && !learner_.done())
    for (msg::SimCommand& c : scheduler_.due(now_())) r.actions.emplace_back(SendCommand{std::move(c)});
  if (now_() - last_status_ >= std::chrono::seconds(1)) {
    publish_status(r.actions, phase_);
    last_status_ = now_();
  }
  return r;
}

std::vector<TrainingAction> TrainingSupervisor::finish()
{
  std::vector<TrainingAction> actions;
  if (!learner_.started()) return actions;
  const bool interrupted =
      phase_ == TrainingPhase::kWaiting || phase_ == TrainingPhase::kCollecting || phase_ == TrainingPhase::kUpdating;
  publish_status(actions, interrupted ? TrainingPhase::kStopped : phase_);
  if (!params_.output_policy.empty() && (learner_.done() || learner_.iteration() > 0)) {
    std::ostringstream comment;
    comment << "curvetrack-learner: " << learning::to_string(params_.rule) << ", " << learner_.iteration()
            << " iterations, " << (learner_.converged() ? "converged" : "not converged");
    actions.emplace_back(WritePolicy{learner_.policy_file(), params_.output_policy, comment.str()});
  }
  return actions;
}

}  // namespace curvetrack::learner
