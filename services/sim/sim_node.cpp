#include "sim/sim_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "dds/graph.hpp"
#include "dds/sample_checks.hpp"
#include "dds/shutdown.hpp"
#include "metrics/signal_metrics.hpp"
#include "path/path_message.hpp"
#include "service/log.hpp"

namespace curvetrack::sim {

namespace msg = curvetrack_msgs::msg;
constexpr dds::topics::Service kSelf = dds::topics::Service::kSim;
using Clock = std::chrono::steady_clock;

struct SimNode::VehicleIo {
  std::unique_ptr<dds::Publisher<msg::Gnss>> gnss;
  std::unique_ptr<dds::Publisher<msg::Imu>> imu;
  std::unique_ptr<dds::Publisher<msg::Airspeed>> airspeed;
  std::unique_ptr<dds::Publisher<msg::SimTruth>> truth;
  std::unique_ptr<dds::Publisher<msg::VehicleState>> state;
  std::unique_ptr<dds::Publisher<msg::EpisodeStart>> episode_pub;
  std::unique_ptr<dds::Subscription<msg::ControlCommand>> command_sub;
  std::unique_ptr<dds::Subscription<msg::SimCommand>> sim_command_sub;
  std::unique_ptr<dds::Subscription<msg::Path>> path_sub;
  std::unique_ptr<dds::Subscription<msg::TrackingStatus>> tracking_sub;
  std::string ns;  // "" for the root namespace; topic names for logs (set before any callback)
  // The controller's tracking error, for the flight summary (tracking_mutex).
  mutable std::mutex tracking_mutex;
  metrics::RunningRms y_e_all;
  std::optional<metrics::RunningRms> y_e_late;  // from the first sample + kSummaryWindow on
  // Realtime command slot (command_mutex_): the latest command of the current episode.
  std::uint32_t episode = 0;
  bool have_latest = false;
  std::int64_t latest_stamp_ns = -1;  // realtime: the state_stamp of the newest command
  double u_v = 0.0, u_w = 0.0;
  std::atomic<std::uint64_t> ignored{0};  // realtime (lockstep: the barrier counts them)
};

namespace {
SimParams with_vehicles(SimParams p, const dds::Node& node)
{
  if (p.vehicles.empty()) p.vehicles.push_back(node.ns());
  return p;
}

Clock::duration wall_duration(double seconds)
{
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}
}  // namespace

SimNode::SimNode(dds::Node& node, SimParams params)
    : node_(node),
      params_(with_vehicles(std::move(params), node)),
      sim_(params_),
      barrier_(sim_.vehicle_count(), wall_duration(params_.lockstep_timeout)),
      loop_timing_(sim_.vehicle_count())
{
  // Latched: a late joiner (an estimator whose reader matched after step 0, a tool) learns the
  // current time at once instead of waiting for, or missing, the next step.
  clock_pub_ = node_.create_publisher(dds::topics::kClock, kSelf);
  for (std::size_t i = 0; i < sim_.vehicle_count(); ++i) {
    auto io = std::make_unique<VehicleIo>();
    const std::string& vehicle = sim_.vehicle_name(i);
    io->ns = vehicle == "/" ? "" : vehicle;
    // keep_all streams with the sim's (pacing) bound: a recorder that lags is repaired, never
    // overwritten (deliver()).
    if (params_.publish_sensors) {
      io->gnss = node_.create_publisher(dds::topics::kGnss, kSelf, vehicle);
      io->imu = node_.create_publisher(dds::topics::kImu, kSelf, vehicle);
      io->airspeed = node_.create_publisher(dds::topics::kAirspeed, kSelf, vehicle);
    }
    io->truth = node_.create_publisher(dds::topics::kSimTruth, kSelf, vehicle);
    if (params_.publish_state) io->state = node_.create_publisher(dds::topics::kState, kSelf, vehicle);
    io->episode_pub = node_.create_publisher(dds::topics::kEpisode, kSelf, vehicle);
    io_.push_back(std::move(io));
  }
  diagnostics_ = std::make_unique<service::Diagnostics>(node_, "sim");
  // Subscriptions last: their callbacks may run at once and use everything above.
  for (std::size_t i = 0; i < sim_.vehicle_count(); ++i) {
    VehicleIo& io = *io_[i];
    const std::string& vehicle = sim_.vehicle_name(i);
    io.command_sub = node_.create_subscription(dds::topics::kControlCommand, kSelf, vehicle,
                                               [this, i](const msg::ControlCommand& m, const dds::MessageInfo& info) {
                                                 on_command(i, m, info.reception_timestamp_ns);
                                               });
    io.sim_command_sub = node_.create_subscription(
        dds::topics::kSimCommand, kSelf, vehicle,
        [this, i](const msg::SimCommand& m, const dds::MessageInfo&) { on_sim_command(i, m); });
    io.path_sub = node_.create_subscription(dds::topics::kPath, kSelf, vehicle,
                                            [this, i](const msg::Path& m, const dds::MessageInfo&) { on_path(i, m); });
    // Best effort: the summary must never pace the loop (a lost sample only narrows the RMS).
    io.tracking_sub = node_.create_subscription(
        dds::topics::kTracking, kSelf, vehicle,
        [this, i](const msg::TrackingStatus& m, const dds::MessageInfo&) { on_tracking(i, m); });
  }
  if (params_.model == VehicleModel::kFixedWing &&
      (!params_.airframe_holds(params_.box.v_min) || !params_.airframe_holds(params_.box.v_max)))
    service::log::warn() << "the box " << params_.box.v_min << " <= u_v <= " << params_.box.v_max
                         << " m/s asks for airspeeds the airframe cannot hold (fixed_wing.airspeed_min "
                         << params_.airspeed_min << ", airspeed_max " << params_.airspeed_max
                         << " m/s): its autopilot flies such commands at the limit "
                         << "(counted as unflyable_commands); a lighter airframe: deploy/params/airframe_hil.yaml";
  // Below the slowest level trim the autopilot's airspeed floor lets the airframe sink (13.5 kg
  // with airspeed_min 9.5 m/s flew 90 m low, and nothing said so).
  if (const auto slowest = params_.slowest_level_trim_above_min())
    service::log::warn() << "fixed_wing.airspeed_min " << params_.airspeed_min
                         << " m/s is below what the airframe holds in level flight: at " << params_.airframe().mass
                         << " kg its slowest level trim is " << *slowest
                         << " m/s; slower commands lose altitude (raise airspeed_min, or lower fixed_wing.mass)";
}

SimNode::~SimNode()
{
  for (auto& io : io_) {  // no callback may run into a half-destroyed node
    io->command_sub.reset();
    io->sim_command_sub.reset();
    io->path_sub.reset();
    io->tracking_sub.reset();
  }
}

void SimNode::on_command(std::size_t i, const msg::ControlCommand& m, std::int64_t arrival_ns)
{
  if (!dds::accept_stamp(node_, io_[i]->ns + "/control/command", "state_stamp", m.state_stamp())) return;
  const std::int64_t stamp_ns = time::from_idl(m.state_stamp());
  if (!std::isfinite(m.u_v()) || !std::isfinite(m.u_w()))  // still this step's answer: the box holds the last valid one
    service::log::warn_once("sim:command:non-finite",
                            "non-finite u_v/u_w on " + io_[i]->ns + "/control/command" +
                                " (the last valid command is flown, counted as non_finite_commands)");
  std::unique_lock<std::mutex> lock(command_mutex_);
  if (params_.mode == SimMode::kLockstep) {
    switch (barrier_.offer(i, stamp_ns, m.episode(), m.u_v(), m.u_w())) {
      case LockstepBarrier::Reply::kIgnored:
      case LockstepBarrier::Reply::kAccepted:
        return;
      case LockstepBarrier::Reply::kLastWhileDelivering:  // the step's outputs are still going out
        command_cv_.notify_all();
        return;
      case LockstepBarrier::Reply::kLast: {
        // The step's last command: advance here, in the DDS receive thread.
        const auto commands = barrier_.claim();
        lock.unlock();
        finish_step(commands);
        open_step();
        return;
      }
    }
    return;
  }
  VehicleIo& io = *io_[i];
  if (m.episode() == io.episode) {
    io.have_latest = true;
    io.latest_stamp_ns = stamp_ns;
    io.u_v = m.u_v();
    io.u_w = m.u_w();
    loop_timing_.command_arrived(i, stamp_ns, arrival_ns);
    return;
  }
  ++io.ignored;
}

void SimNode::on_sim_command(std::size_t i, const msg::SimCommand& m)
{
  std::string why;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    why = sim_.submit(from_msg(m), i);
  }
  if (!why.empty()) {
    diagnostics_->increment("rejected_sim_commands");
    service::log::warn_once("sim:sim_command:" + why, "rejected a " + io_[i]->ns + "/sim/command" + " sample (kind " +
                                                          std::to_string(m.kind()) + ", vehicle '" + m.vehicle() +
                                                          "'): " + why);
  }
}

void SimNode::on_path(std::size_t i, const msg::Path& m)
{
  try {
    path::Path path = path::path_from_msg(m);
    std::lock_guard<std::mutex> lock(sim_mutex_);
    sim_.set_path(i, m.path_id(), std::isfinite(m.v_d()) ? m.v_d() : 0.0, std::move(path));
  } catch (const std::exception& e) {
    ++rejected_paths_;
    diagnostics_->increment("rejected_paths");
    service::log::warn_once("sim:path",
                            "rejected a " + io_[i]->ns + "/mission/path" + " sample (control_points): " + e.what());
  }
}

namespace {
constexpr double kSummaryWindow = 20.0;  // [s] the report's convergence window
}

void SimNode::on_tracking(std::size_t i, const msg::TrackingStatus& m)
{
  if (!dds::accept_stamp(node_, io_[i]->ns + "/control/tracking", "header.stamp", m.header().stamp())) return;
  const double t = time::to_seconds(time::from_idl(m.header().stamp()));
  if (!std::isfinite(m.y_e())) return;
  VehicleIo& io = *io_[i];
  std::lock_guard<std::mutex> lock(io.tracking_mutex);
  if (!io.y_e_late) io.y_e_late.emplace(t + kSummaryWindow);
  io.y_e_all.add(t, m.y_e());
  io.y_e_late->add(t, m.y_e());
}

void SimNode::wait_for_recorder(const std::chrono::steady_clock::time_point& deadline)
{
  // The recorder subscribes to a topic when it discovers its writer. Wait until the named node
  // reads each topic it is to record, so the recording starts at step 0: on the sim's own topics
  // until the recorder's reader has matched this writer (discovery alone is not enough: with
  // security each pair of participants handshakes before its endpoints match), on the others
  // (commands, tracking, the mission) until its reader exists, i.e. it found their writer.
  const std::string& wanted = params_.wait_for_recorder;
  auto is_recorder = [&](const std::string& node) {
    if (wanted.front() == '/') return node == wanted;
    return node == "/" + wanted ||
           (node.size() > wanted.size() + 1 &&
            node.compare(node.size() - wanted.size() - 1, std::string::npos, "/" + wanted) == 0);
  };
  auto own_writer = [](const VehicleIo& io, const std::string& relative) -> const dds::WriterEndpoint* {
    if (relative == "sim/truth") return io.truth.get();
    if (relative == "sim/episode") return io.episode_pub.get();
    if (relative == "state") return io.state.get();
    if (relative == "sensors/gnss") return io.gnss.get();
    if (relative == "sensors/imu") return io.imu.get();
    if (relative == "sensors/airspeed") return io.airspeed.get();
    return nullptr;
  };
  dds::Graph graph(node_);
  std::vector<std::string> missing;
  for (;;) {
    const std::uint64_t seen = graph.generation();
    std::set<std::string> read, recorders;
    for (const auto& e : graph.endpoints())
      if (e.kind == dds::DiscoveredEndpoint::Kind::kReader && is_recorder(e.node)) {
        read.insert(e.topic);
        recorders.insert(e.participant);
      }
    missing.clear();
    for (const auto& io : io_)
      for (const std::string& relative : params_.recorder_topics) {
        const std::string topic = io->ns + "/" + relative;
        bool reads = read.count(topic) > 0;
        if (const dds::WriterEndpoint* writer = own_writer(*io, relative); reads && writer)
          reads = std::any_of(recorders.begin(), recorders.end(),
                              [&](const std::string& p) { return writer->status().matched_with(p); });
        if (!reads) missing.push_back(topic);
      }
    if (missing.empty() || dds::Shutdown::requested()) break;
    if (Clock::now() >= deadline) {
      std::string topics;
      for (const auto& t : missing) topics += " " + t;
      service::log::warn() << "recorder '" << wanted << "' does not read" << topics
                           << " within startup_timeout; starting anyway (the recording may lack the first steps)";
      return;
    }
    // A match is no graph change: poll it too.
    graph.wait_for_change(seen, std::chrono::milliseconds(20));
  }
}

void SimNode::wait_for_peers()
{
  if (params_.mode != SimMode::kLockstep || params_.startup_timeout <= 0) return;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(params_.startup_timeout));
  // Volatile readers miss what is written before they match: wait until the loop's peers exist
  // (in slices, so a SIGINT/SIGTERM during the wait is honoured at once).
  auto matched = [&](auto&& has_match) {
    while (!dds::Shutdown::requested()) {
      if (has_match(std::chrono::milliseconds(100))) return true;
      if (Clock::now() >= deadline) return false;
    }
    return false;
  };
  bool all_matched = true;
  for (std::size_t i = 0; i < io_.size(); ++i) {
    VehicleIo& io = *io_[i];
    bool ok = matched([&](auto t) { return io.command_sub->wait_for_publishers(1, t); });
    if (io.state) ok = matched([&](auto t) { return io.state->wait_for_subscribers(1, t); }) && ok;
    if (params_.wait_for_truth_reader) ok = matched([&](auto t) { return io.truth->wait_for_subscribers(1, t); }) && ok;
    if (!io.state && io.gnss) {
      ok = matched([&](auto t) { return io.gnss->wait_for_subscribers(1, t); }) && ok;
      ok = matched([&](auto t) { return io.imu->wait_for_subscribers(1, t); }) && ok;
      ok = matched([&](auto t) { return io.airspeed->wait_for_subscribers(1, t); }) && ok;
      ok = matched([&](auto t) { return clock_pub_->wait_for_subscribers(1, t); }) && ok;
    }
    // The step-0 EpisodeStart (latched) must reach the loop before step 0: a controller that gets
    // it after its first states anchors its VTP elsewhere, an estimator resets after fusing. Every
    // peer of the loop listens to sim/episode: the controllers and (no publish_state) the sensor readers.
    const std::size_t loop_peers = io.command_sub->matched_count() + (io.state || !io.gnss ? 0 : io.gnss->matched_count());
    ok = matched([&](auto t) { return io.episode_pub->wait_for_subscribers(loop_peers, t); }) && ok;
    if (!ok) {
      service::log::warn() << sim_.vehicle_name(i) << ": peers not all matched within startup_timeout; starting anyway";
    }
    all_matched = all_matched && ok;
    if (dds::Shutdown::requested()) return;
  }
  // The loop's peers are there, but a controller may still be getting its mission (from another
  // participant; with security after its own handshake with it): step 0 waits for its command up
  // to startup_timeout, not lockstep_timeout, so that it flies the command a quick start would.
  if (all_matched && params_.startup_timeout > params_.lockstep_timeout) {
    std::lock_guard<std::mutex> lock(command_mutex_);
    barrier_.set_first_step_timeout(wall_duration(params_.startup_timeout));
  }
  if (!params_.wait_for_recorder.empty()) wait_for_recorder(deadline);
  // These were the writers' sides of discovery; a reader accepts samples once its side has matched
  // too (a latched sample refused before that is repaired only at the next heartbeat, 0.1 s).
  dds::Shutdown::wait_for(std::chrono::milliseconds(200));
}

void SimNode::log_crash(const VehicleOutputs& o)
{
  const GroundState& g = sim_.ground(o.vehicle);
  std::ostringstream what;
  what << sim_.vehicle_name(o.vehicle) << " crashed at t = " << g.crash_time << " s: altitude " << g.crash_z
       << " m reached floor_altitude " << params_.floor_altitude << " m at (x, y) = (" << g.crash_x << ", " << g.crash_y
       << ") m; it is no longer stepped (a reset flies it again)";
  service::log::error(what.str());
}

void SimNode::publish(const std::vector<VehicleOutputs>& out, std::int64_t t_ns)
{
  std::vector<Publication> p;
  p.reserve(16);
  auto add = [&p](auto& publisher, auto message) {
    auto* pub = publisher.get();
    p.push_back({pub, [pub, m = std::move(message)] { return pub->publish(m); }});
  };
  const double altitude = sim_.altitude_command();
  for (const VehicleOutputs& o : out) {
    VehicleIo& io = *io_[o.vehicle];
    if (o.episode_start) add(io.episode_pub, episode_msg(*o.episode_start));
    if (o.crashed_now) {
      log_crash(o);
      add(io.truth, truth_msg(o.truth, t_ns, o.step, o.episode, altitude, true));
    }
    if (!o.running) continue;
    if (io.gnss) {
      for (const auto& s : o.gnss) add(io.gnss, gnss_msg(s));
      for (const auto& s : o.imu) add(io.imu, imu_msg(s));
      for (const auto& s : o.airspeed) add(io.airspeed, airspeed_msg(s));
    }
    // A stream nobody reads is not written (a volatile writer gives a later reader none of it anyway):
    // in fleet training that is a sample less per vehicle and step.
    if (io.truth->matched_count() > 0)
      add(io.truth, truth_msg(o.truth, t_ns, o.step, o.episode, altitude, false));
    else
      ++unread_truth_steps_;
    if (io.state) add(io.state, perfect_state_msg(o.truth, t_ns));
  }
  add(clock_pub_, clock_msg(t_ns));
  deliver(std::move(p));
}

void SimNode::deliver(std::vector<Publication> publications)
{
  std::size_t i = 0;
  while (i < publications.size() && publications[i].write()) ++i;
  if (params_.mode == SimMode::kLockstep && i == publications.size()) {
    std::lock_guard<std::mutex> lock(command_mutex_);
    // Every awaited command came during the writes (or none is awaited): the main thread advances.
    if (barrier_.delivered()) command_cv_.notify_all();
    return;
  }
  if (i == publications.size()) return;
  if (params_.mode != SimMode::kLockstep) {  // realtime: the wall clock does not wait
    for (; i < publications.size(); ++i)
      if (!publications[i].write()) {
        ++unpublished_;
        service::log::warn_once(
            "sim:unpublished:" + publications[i].writer->topic_name(),
            "a " + publications[i].writer->topic_name() +
                " sample was dropped: a reliable reader (a recorder?) did not keep up (realtime does not wait; "
                "counted as unpublished_samples)");
      }
    return;
  }
  ++throttled_steps_;
  std::deque<Publication> rest(std::make_move_iterator(publications.begin() + static_cast<std::ptrdiff_t>(i)),
                               std::make_move_iterator(publications.end()));
  // The main thread writes the rest (a receive thread must not wait for acknowledgments it would
  // itself deliver); the step stays undelivered until then.
  std::lock_guard<std::mutex> lock(command_mutex_);
  pending_publications_ = std::move(rest);
  command_cv_.notify_all();
}

void SimNode::deliver_pending(std::deque<Publication> publications)
{
  const auto start = Clock::now();
  bool told = false;
  while (!publications.empty()) {
    if (publications.front().write()) {
      publications.pop_front();
      continue;
    }
    if (dds::Shutdown::requested()) {
      unpublished_ += publications.size();
      return;
    }
    if (!told && Clock::now() - start > std::chrono::seconds(1)) {
      told = true;
      service::log::warn()
          << publications.front().writer->topic_name()
          << ": waiting for a reliable reader's acknowledgments for over 1 s (a slow or dead recorder? a killed "
             "reader is dropped after its lease); the loop waits, nothing is lost";
    }
    publications.front().writer->wait_for_acknowledgments(std::chrono::milliseconds(20));
  }
}

void SimNode::update_diagnostics()
{
  std::lock_guard<std::mutex> sim_lock(sim_mutex_);  // after command_mutex_ (the callers hold it)
  std::uint64_t steps = sim_.step_index(), clipped = 0, non_finite = 0, timeouts = 0, ignored = 0, resets = 0;
  std::uint64_t unflyable = 0, crashes = 0;
  std::string crashed;  // the vehicles on the ground now
  for (std::size_t i = 0; i < io_.size(); ++i) {
    const VehicleCounters& c = sim_.counters(i);
    clipped += c.clipped_commands;
    non_finite += c.non_finite_commands;
    resets += c.resets;
    unflyable += c.unflyable_commands;
    crashes += c.crashes;
    timeouts += barrier_.timeouts(i);
    ignored += barrier_.ignored(i) + io_[i]->ignored;
    if (sim_.ground(i).crashed) crashed += (crashed.empty() ? "" : ", ") + sim_.vehicle_name(i);
  }
  if (!sim_.first_unflyable().empty())
    service::log::warn_once("sim:unflyable", sim_.first_unflyable() + " (counted as unflyable_commands)");
  diagnostics_->counter("steps").store(static_cast<std::int64_t>(steps));
  diagnostics_->counter("clipped_commands").store(static_cast<std::int64_t>(clipped));
  diagnostics_->counter("non_finite_commands").store(static_cast<std::int64_t>(non_finite));
  diagnostics_->counter("lockstep_timeouts").store(static_cast<std::int64_t>(timeouts));
  diagnostics_->counter("ignored_commands").store(static_cast<std::int64_t>(ignored));
  diagnostics_->counter("resets").store(static_cast<std::int64_t>(resets));
  diagnostics_->counter("unflyable_commands").store(static_cast<std::int64_t>(unflyable));
  diagnostics_->counter("crashes").store(static_cast<std::int64_t>(crashes));
  diagnostics_->counter("throttled_steps").store(static_cast<std::int64_t>(throttled_steps_.load()));
  diagnostics_->counter("unpublished_samples").store(static_cast<std::int64_t>(unpublished_.load()));
  diagnostics_->counter("unread_truth_steps").store(static_cast<std::int64_t>(unread_truth_steps_.load()));
  if (!crashed.empty())
    diagnostics_->set_status(service::Level::kError, "crashed (reached floor_altitude): " + crashed);
  else if (clipped > 0 || non_finite > 0)
    diagnostics_->set_status(service::Level::kWarn, "commands outside the actuator box were clipped");
  else if (unflyable > 0)
    diagnostics_->set_status(service::Level::kWarn, "commanded airspeeds outside what the airframe holds");
  else if (crashes > 0)
    diagnostics_->set_status(service::Level::kWarn, "a vehicle crashed earlier (reset since)");
  else if (timeouts > 0)
    diagnostics_->set_status(service::Level::kWarn, "lockstep timeouts");
}

bool SimNode::run_complete() const
{
  if (params_.max_steps > 0 && sim_.step_index() >= params_.max_steps) return true;
  if (params_.stop_when_all_crashed && sim_.all_crashed()) return true;
  return params_.duration > 0 && sim_.time_ns() >= std::llround(params_.duration * 1e9);
}

void SimNode::finish_step(const StepCommands& commands)
{
  std::lock_guard<std::mutex> lock(sim_mutex_);
  for (std::size_t i = 0; i < io_.size(); ++i)
    if (commands[i]) sim_.set_command(i, commands[i]->first, commands[i]->second);
  sim_.end_step();
}

void SimNode::open_step()
{
  std::vector<VehicleOutputs> out;
  std::int64_t t_ns = 0;
  bool over;
  {
    std::lock_guard<std::mutex> lock(sim_mutex_);
    over = dds::Shutdown::requested() || run_complete();
    if (!over) {
      out = sim_.begin_step();
      t_ns = sim_.time_ns();
    }
  }
  if (over) {  // (command_mutex_ is never taken under sim_mutex_: update_diagnostics nests them the other way)
    std::lock_guard<std::mutex> lock(command_mutex_);
    barrier_.finish();
    command_cv_.notify_all();
    return;
  }
  std::vector<LockstepBarrier::Expectation> expected(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) expected[i] = {out[i].running, out[i].episode};
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    barrier_.open(t_ns, expected);
  }
  // Commands for this step can only follow these outputs: the step is open before they leave.
  publish(out, t_ns);
}

int SimNode::run_lockstep()
{
  open_step();
  std::unique_lock<std::mutex> lock(command_mutex_);
  barrier_.restart_timeout(Clock::now());
  auto last_diag = Clock::now();
  while (!barrier_.finished()) {
    // In slices, so a SIGINT/SIGTERM and the diagnostics are served without a callback into this object.
    command_cv_.wait_for(lock, std::chrono::milliseconds(50), [&] {
      return barrier_.finished() || !pending_publications_.empty() || barrier_.releasable();
    });
    if (!pending_publications_.empty()) {  // outputs a reader has not made room for yet
      std::deque<Publication> rest;
      rest.swap(pending_publications_);
      lock.unlock();
      deliver_pending(std::move(rest));
      lock.lock();
      barrier_.delivered();
      barrier_.restart_timeout(Clock::now());  // the step's commands can only come now
      continue;
    }
    const auto now = Clock::now();
    if (now - last_diag > std::chrono::milliseconds(200)) {
      update_diagnostics();
      last_diag = now;
    }
    if (barrier_.finished()) break;
    const LockstepBarrier::Verdict verdict = barrier_.poll(now, dds::Shutdown::requested());
    if (verdict == LockstepBarrier::Verdict::kWait) continue;
    if (verdict == LockstepBarrier::Verdict::kReleaseTimedOut)
      for (const std::size_t i : barrier_.missing()) {  // steps with its last command
        const std::string& ns = io_[i]->ns;
        service::log::warn_once("sim:timeout:" + ns,
                                "lockstep timeout: no " + ns + "/control/command for the step at t = " +
                                    std::to_string(static_cast<double>(barrier_.stamp_ns()) * 1e-9) + " s within " +
                                    std::to_string(std::chrono::duration<double>(barrier_.step_timeout()).count()) +
                                    " s; stepping with the last command");
      }
    const auto commands = barrier_.claim();
    lock.unlock();
    finish_step(commands);
    open_step();
    lock.lock();
    barrier_.restart_timeout(Clock::now());
  }
  return 0;
}

void SimNode::run_realtime()
{
  const auto wall_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(params_.dt / params_.realtime_factor));
  const auto start = Clock::now();
  const std::int64_t timed_from = seconds_to_stamp_ns(params_.realtime_loop_from);  // LoopTiming
  auto last_diag = start;
  while (!dds::Shutdown::requested()) {
    {
      std::lock_guard<std::mutex> lock(sim_mutex_);
      if (run_complete()) break;
    }
    std::vector<VehicleOutputs> out;
    std::int64_t t_ns;
    {
      std::lock_guard<std::mutex> lock(sim_mutex_);
      out = sim_.begin_step();
      t_ns = sim_.time_ns();
    }
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      for (std::size_t i = 0; i < io_.size(); ++i) {
        io_[i]->episode = out[i].episode;
        if (out[i].episode_start) io_[i]->have_latest = false;  // a command for the old episode is void
      }
      if (t_ns >= timed_from)
        loop_timing_.step_published(t_ns, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                              std::chrono::system_clock::now().time_since_epoch())
                                              .count());
    }
    publish(out, t_ns);
    StepCommands commands(io_.size());
    const auto wake = start + wall_period * static_cast<long long>(sim_.step_index() + 1);
    const auto now = Clock::now();
    if (wake > now) dds::Shutdown::wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(wake - now));
    {
      std::lock_guard<std::mutex> lock(command_mutex_);
      for (std::size_t i = 0; i < io_.size(); ++i)
        if (io_[i]->have_latest) {
          commands[i] = std::make_pair(io_[i]->u_v, io_[i]->u_w);
          if (out[i].running && t_ns >= timed_from) loop_timing_.step_flown(i, io_[i]->latest_stamp_ns == t_ns);
        }
    }
    finish_step(commands);
    if (Clock::now() - last_diag > std::chrono::milliseconds(200)) {
      std::lock_guard<std::mutex> lock(command_mutex_);
      update_diagnostics();
      last_diag = Clock::now();
    }
  }
}

int SimNode::run()
{
  if (params_.mode == SimMode::kLockstep && params_.startup_timeout > 0)
    service::log::info() << "waiting up to " << params_.startup_timeout << " s for the controller"
                         << (params_.publish_state ? "" : " and estimator");
  wait_for_peers();
  service::log::info() << "running " << sim_.vehicle_count() << " " << to_string(params_.model) << " vehicle(s) in "
                       << to_string(params_.mode) << " mode, dt " << params_.dt << " s";
  const auto start = Clock::now();
  if (params_.mode == SimMode::kLockstep) run_lockstep();
  else run_realtime();
  wall_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  flush_writers();
  warn_of_unread_truth();
  {
    std::lock_guard<std::mutex> lock(command_mutex_);
    update_diagnostics();
  }
  diagnostics_->publish_now();
  const std::string text = summary();
  std::cout << text << summary_lines() << std::flush;
  if (!params_.summary_file.empty()) {
    std::ofstream f(params_.summary_file);
    f << text;
    if (!f) {
      service::log::error() << "cannot write summary_file '" << params_.summary_file << "'";
      return 1;
    }
  }
  return 0;
}

void SimNode::warn_of_unread_truth() const
{
  // sim/truth is written only while someone reads it. A reader there for part of the run only (a
  // recorder started on its own, matched late) holds a recording without the other steps, and
  // nothing else would say so.
  std::uint64_t written = 0;
  for (const auto& io : io_) written += io->truth->published_count();
  const std::uint64_t unread = unread_truth_steps_.load();
  if (written > 0 && unread > 0)
    service::log::warn() << "sim/truth had no reader for " << unread << " of " << unread + written
                         << " vehicle steps: a recording of it lacks them (a recorder started on its own? the launch "
                            "files' record:= makes the sim wait for it: wait_for_recorder)";
}

void SimNode::flush_writers()
{
  // The run ends faster than a recorder drains: a writer deleted with samples not yet acknowledged
  // takes them with it (a recording of a 0.3 s lockstep flight held 273 of its 500 sim/truth
  // samples). Bounded, so a dead reader only delays the exit.
  std::vector<dds::WriterEndpoint*> writers{clock_pub_.get()};
  auto add = [&writers](const auto& publisher) {
    if (publisher) writers.push_back(publisher.get());
  };
  for (const auto& io : io_) {
    add(io->gnss);
    add(io->imu);
    add(io->airspeed);
    add(io->truth);
    add(io->state);
    add(io->episode_pub);
  }
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  for (dds::WriterEndpoint* w : writers) {
    while (!w->wait_for_acknowledgments(std::chrono::milliseconds(100))) {
      if (dds::Shutdown::requested() || Clock::now() >= deadline) {
        service::log::warn()
            << w->topic_name()
            << ": a reliable reader has not acknowledged every sample at the end of the run; exiting anyway";
        return;
      }
    }
  }
}

RunFigures SimNode::figures() const
{
  RunFigures f;
  f.wall_seconds = wall_seconds_;
  f.rejected_paths = rejected_paths_.load();
  f.throttled_steps = throttled_steps_.load();
  f.unpublished_samples = unpublished_.load();
  f.clock_published = clock_pub_->published_count();
  if (params_.mode == SimMode::kRealtime) {
    RealtimeLoopFigures r;
    r.samples = loop_timing_.samples();
    r.p50_ms = loop_timing_.percentile_ms(50);
    r.p99_ms = loop_timing_.percentile_ms(99);
    r.max_ms = loop_timing_.max_ms();
    r.missed_periods = loop_timing_.missed();
    f.realtime_loop = r;
  }
  for (std::size_t i = 0; i < io_.size(); ++i) {
    const VehicleIo& io = *io_[i];
    VehicleRunFigures v;
    v.lockstep_timeouts = barrier_.timeouts(i);
    v.ignored_commands = barrier_.ignored(i) + io.ignored;
    v.missed_periods = loop_timing_.missed(i);
    // Samples written per topic (a recording of the run must hold as many).
    v.published = {{"sim/truth", io.truth->published_count()}, {"sim/episode", io.episode_pub->published_count()}};
    if (io.gnss) {
      v.published.emplace_back("sensors/gnss", io.gnss->published_count());
      v.published.emplace_back("sensors/imu", io.imu->published_count());
      v.published.emplace_back("sensors/airspeed", io.airspeed->published_count());
    }
    if (io.state) v.published.emplace_back("state", io.state->published_count());
    {
      std::lock_guard<std::mutex> lock(io.tracking_mutex);
      v.tracking_samples = io.y_e_all.samples();
      v.y_e_rmse = io.y_e_all.value();
      if (io.y_e_late) v.y_e_rmse_late = io.y_e_late->value();
    }
    f.vehicles.push_back(std::move(v));
  }
  return f;
}

std::string SimNode::summary_lines() const
{
  const RunFigures f = figures();
  std::lock_guard<std::mutex> lock(sim_mutex_);
  return sim::summary_lines(sim_, f);
}

std::string SimNode::summary() const
{
  const RunFigures f = figures();
  std::lock_guard<std::mutex> lock(sim_mutex_);
  return run_summary(params_, sim_, f);
}

}  // namespace curvetrack::sim
