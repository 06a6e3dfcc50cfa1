#include "controller/controller_node.hpp"

#include "dds/shutdown.hpp"
#include "estimation/vehicle_state_message.hpp"
#include "service/log.hpp"
#include "time/clock.hpp"
#include "time/rate.hpp"

namespace curvetrack::controller {

namespace msg = curvetrack_msgs::msg;
constexpr dds::topics::Service kSelf = dds::topics::Service::kController;

ControllerNode::ControllerNode(dds::Node& node, service::ServiceClock& clock, OnboardController logic,
                               const std::string& vehicle)
    : node_(node),
      vehicle_(vehicle.empty() ? node.ns() : vehicle),
      prefix_(vehicle.empty() ? std::string() : vehicle + "/"),
      label_(vehicle.empty() ? std::string() : vehicle + ": "),
      clock_(clock),
      diagnostics_(node, "controller", std::chrono::milliseconds(1000), vehicle),
      logic_(std::move(logic))
{
  sync_counters();
  diagnostics_.set_status(service::Level::kWarn, "waiting for mission/path");
  // Durable, like state and /clock: an answer written before the sim's reader matched on this
  // side still arrives (discovery completes at different times on the two sides). keep_all: a
  // lagging recorder is repaired from the history (a loop stream of dds/topics.hpp).
  command_pub_ = node_.create_publisher(dds::topics::kControlCommand, kSelf, vehicle);
  tracking_pub_ = node_.create_publisher(dds::topics::kTracking, kSelf, vehicle);
  sample_pub_ = node_.create_publisher(dds::topics::kSamples, kSelf, vehicle);
  path_sub_ = node_.create_subscription(
      dds::topics::kPath, kSelf, vehicle, [this](const msg::Path& m, const dds::MessageInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        const std::string why = logic_.set_path(m);
        if (!why.empty())
          service::log::warn_once("controller:path:" + vehicle_, label_ + why);
        else {
          service::log::info() << label_ << "path " << m.path_id() << " (" << m.control_points().size()
                               << " control points, v_d " << m.v_d() << ")";
          diagnostics_.set_status(service::Level::kOk, "tracking path " + std::to_string(m.path_id()));
          // A state that came before the path is answered now: in lockstep the sim still waits for it.
          // (No /clock yet in sim time: nothing can have gone stale.)
          const time::TimePoint now = clock_.now();
          if (auto out = logic_.answer_unanswered(now.is_valid() ? std::optional<std::int64_t>(now.nanoseconds())
                                                                 : std::nullopt))
            publish(*out);
        }
        sync_counters();
      });
  policy_sub_ = node_.create_subscription(
      dds::topics::kPolicy, kSelf, vehicle, [this](const msg::Policy& m, const dds::MessageInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        std::string why;
        const PolicyDecision d = logic_.offer_policy(m, &why);
        if (d == PolicyDecision::kApplied)
          service::log::info() << label_ << "policy " << why << " applied";
        else if (d != PolicyDecision::kDuplicate)
          service::log::warn_once(std::string("controller:policy:") + to_string(d) + ":" + vehicle_,
                                  label_ + "learning/policy rejected (" + std::string(to_string(d)) + "): " + why);
        sync_counters();
      });
  episode_sub_ = node_.create_subscription(
      dds::topics::kEpisode, kSelf, vehicle, [this](const msg::EpisodeStart& m, const dds::MessageInfo&) {
        if (!m.vehicle().empty() && m.vehicle() != vehicle_) return;
        std::lock_guard<std::mutex> lock(mutex_);
        const std::int64_t rejected_before = logic_.counters().rejected_episodes;
        if (logic_.on_episode(m)) {
          if (auto out = logic_.recompute()) publish(*out);
        }
        if (logic_.counters().rejected_episodes > rejected_before)
          node_.reject_sample(topic("sim/episode"), logic_.last_rejection().field, logic_.last_rejection().why);
        sync_counters();
      });
  state_sub_ = node_.create_subscription(
      dds::topics::kState, kSelf, vehicle, [this](const msg::VehicleState& m, const dds::MessageInfo&) {
        std::lock_guard<std::mutex> lock(mutex_);
        const bool was_safe = logic_.in_safe_mode();
        const std::int64_t rejected_before = logic_.counters().rejected_states;
        auto out = logic_.on_state(estimation::from_msg(m));  // the rules have checked its stamp and status
        if (logic_.counters().rejected_states > rejected_before) {
          node_.reject_sample(topic("state"), logic_.last_rejection().field,
                              logic_.last_rejection().why + " (also counted as rejected_states; no command)");
          diagnostics_.counter("rejected_states") = logic_.counters().rejected_states;
        }
        if (out) {
          publish(*out);
          // Only once safe mode has really ended: an INITIALIZING or FAILED state is answered with the
          // safe command and keeps it (it used to print "state is back" too, then again at the next
          // good state).
          if (was_safe && !logic_.in_safe_mode()) {
            service::log::info() << label_ << "state is back, leaving the safe command";
            diagnostics_.set_status(service::Level::kOk, "tracking");
          }
        }
      });
  if (time::SimClock* sim = clock_.sim_clock()) {
    // Sim time: check once per /clock step, in the /clock callback (no extra thread wake-up per
    // lockstep step), so the safe command's state_stamp is exactly that step's time.
    advance_sub_ = sim->on_advance([this](const time::TimePoint& now, const time::TimePoint&) { watchdog(now); });
  }
}

ControllerNode::~ControllerNode()
{
  advance_sub_.reset();
  state_sub_.reset();
  episode_sub_.reset();
  policy_sub_.reset();
  path_sub_.reset();
}

void ControllerNode::publish(const StepOutput& out)
{
  command_pub_->publish(out.command);
  // Volatile: a later reader would get none of what is written before it matches (training: no reader).
  if (out.has_tracking && tracking_pub_->matched_count() > 0) tracking_pub_->publish(out.tracking);
  if (out.sample) sample_pub_->publish(*out.sample);
}

void ControllerNode::sync_counters()
{
  const ControllerCounters& c = logic_.counters();
  diagnostics_.counter("paths_applied") = c.paths_applied;
  diagnostics_.counter("rejected_paths") = c.rejected_paths;
  diagnostics_.counter("policies_applied") = c.policies_applied;
  diagnostics_.counter("rejected_policies") = c.rejected_policies;
  diagnostics_.counter("rejected_states") = c.rejected_states;
  diagnostics_.counter("rejected_episodes") = c.rejected_episodes;
  diagnostics_.counter("old_states") = c.old_states;
  diagnostics_.counter("unusable_states") = c.unusable_states;
  diagnostics_.counter("stale_state") = c.stale_state;
  diagnostics_.counter("clipped_commands") = c.clipped_commands;
  diagnostics_.counter("nonfinite_commands") = c.nonfinite_commands;
  diagnostics_.counter("dropped_intervals") = c.dropped_intervals;
  diagnostics_.counter("samples") = c.samples;
  diagnostics_.counter("episodes") = c.episodes;
  diagnostics_.counter("policy_version") = logic_.policy_version();
}

void ControllerNode::watchdog(const time::TimePoint& now)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (now.is_valid()) {
    const bool was_safe = logic_.in_safe_mode();
    if (auto safe = logic_.safe_command(now.nanoseconds())) {
      command_pub_->publish(*safe);
      if (!was_safe) {
        service::log::warn() << label_ << "state older than " << logic_.params().state_timeout
                             << " s: safe command u_v = " << safe->u_v() << ", u_w = 0";
        diagnostics_.set_status(service::Level::kError, "stale state: safe command");
      }
    }
  }
  sync_counters();
}

void ControllerNode::watchdog_tick() { watchdog(clock_.now()); }

void run_controllers(service::ServiceClock& clock, const std::vector<std::unique_ptr<ControllerNode>>& nodes)
{
  if (clock.sim_clock() || nodes.empty()) {
    dds::Shutdown::wait();
    return;
  }
  time::Rate rate(clock.clock(), time::from_seconds(nodes.front()->control_period()));
  while (!dds::Shutdown::requested() && rate.sleep())
    for (const auto& n : nodes) n->watchdog_tick();
}

}  // namespace curvetrack::controller
