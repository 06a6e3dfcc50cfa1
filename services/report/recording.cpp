#include "report/recording.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/input_error.hpp"
#include "curvetrack_msgs/ControlCommandPubSubTypes.h"
#include "curvetrack_msgs/LearnerStatusPubSubTypes.h"
#include "curvetrack_msgs/PathPubSubTypes.h"
#include "curvetrack_msgs/PolicyPubSubTypes.h"
#include "curvetrack_msgs/SimTruthPubSubTypes.h"
#include "curvetrack_msgs/TrackingStatusPubSubTypes.h"
#include "curvetrack_msgs/type_names.hpp"
#include "mcap/channel_metadata.hpp"
#include "mcap/stream_reader.hpp"
#include "report/cdr_codec.hpp"

namespace curvetrack::report {

namespace msg = curvetrack_msgs::msg;

namespace {

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

struct TrackRaw {
  double stamp;
  double log_time;  // [s] when the recorder received it
  std::uint32_t path_id;
  metrics::TrackingSample sample;  // t = stamp for now
  double x_d, y_d, psi_d;
};

struct CommandRaw {
  double stamp;
  double log_time;
  double u_v, u_w;
  std::string controller;
  std::uint32_t episode;
};

struct TruthRaw {
  double stamp;
  double log_time;
  std::uint32_t episode;
  double x, y, z, z_command;
  std::uint64_t clipped;
  bool crashed;
};

// Sorts by time (stable, so equal times keep file order) and keeps the last of equal times: a
// controller that recomputes a step after an episode start republishes for the same stamp.
template <class T, class Time>
void sort_unique_by_time(std::vector<T>& v, Time time)
{
  std::stable_sort(v.begin(), v.end(), [&](const T& a, const T& b) { return time(a) < time(b); });
  std::vector<T> out;
  out.reserve(v.size());
  for (auto& x : v) {
    if (!out.empty() && time(out.back()) == time(x)) out.back() = std::move(x);
    else out.push_back(std::move(x));
  }
  v = std::move(out);
}

// The type a channel carries: its schema name, else its dds_type metadata.
// The channel's type as an IDL name: the schema name (our recordings: the IDL struct), else the
// dds_type metadata (rmw's curvetrack_msgs::msg::dds_::Path_ since the contract took its names).
std::string channel_type(const mcap::StreamReader& reader, const mcap::Channel& channel)
{
  const auto& schemas = reader.schemas();
  const auto schema = schemas.find(channel.schema_id);
  if (schema != schemas.end() && !schema->second.name.empty())
    return curvetrack_msgs::idl_type_name(schema->second.name);
  const auto meta = channel.metadata.find(mcap::channel_metadata::kDdsType);
  return meta == channel.metadata.end() ? std::string() : curvetrack_msgs::idl_type_name(meta->second);
}

bool ends_with(const std::string& text, const std::string& tail)
{
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::string topic_in(const std::string& ns, const std::string& relative)
{
  return (ns == "/" ? std::string() : ns) + "/" + relative;
}

RecordedRun read_recording(const std::string& file, const std::string& ns)
{
  RecordedRun run;
  run.file = file;
  run.ns = ns;
  const std::string tracking_topic = topic_in(ns, "control/tracking");
  const std::string command_topic = topic_in(ns, "control/command");
  const std::string path_topic = topic_in(ns, "mission/path");
  const std::string truth_topic = topic_in(ns, "sim/truth");
  const std::string policy_topic = topic_in(ns, "learning/policy");

  std::vector<TrackRaw> tracking;
  std::vector<CommandRaw> commands;
  std::vector<TruthRaw> truth;
  std::vector<msg::Path> paths;
  std::map<std::string, std::vector<PolicyPoint>> policies;  // topic -> history
  std::map<std::string, std::uint64_t> counts;               // topic -> messages
  std::optional<msg::LearnerStatus> last_learner;
  std::size_t learner_count = 0;

  std::unique_ptr<mcap::StreamReader> reader;
  try {
    reader = std::make_unique<mcap::StreamReader>(file);
  } catch (const std::system_error& e) {
    throw InputError(file, "", 0, "cannot open the recording: " + e.code().message());
  }

  // Which decoder a channel gets, decided at its first message.
  enum class Kind { Ignore, Tracking, Command, Path, Truth, Policy, Learner };
  std::map<std::uint16_t, Kind> kinds;
  // Channels carry the ROS topic name ("/uav1/state"); accept the DDS name ("rt/uav1/state") too.
  auto ros_topic = [](const std::string& topic) { return topic.rfind("rt/", 0) == 0 ? topic.substr(2) : topic; };
  auto kind_of = [&](const mcap::Channel& channel) {
    const std::string topic = ros_topic(channel.topic);
    struct Wanted {
      bool matches;
      Kind kind;
      const char* type;
    };
    const Wanted wanted[] = {
        {topic == tracking_topic, Kind::Tracking, "curvetrack_msgs::msg::TrackingStatus"},
        {topic == command_topic, Kind::Command, "curvetrack_msgs::msg::ControlCommand"},
        {topic == path_topic, Kind::Path, "curvetrack_msgs::msg::Path"},
        {topic == truth_topic, Kind::Truth, "curvetrack_msgs::msg::SimTruth"},
        {ends_with(topic, "/learning/policy"), Kind::Policy, "curvetrack_msgs::msg::Policy"},
        {topic == "/learner/status", Kind::Learner, "curvetrack_msgs::msg::LearnerStatus"},
    };
    for (const auto& w : wanted) {
      if (!w.matches) continue;
      const std::string type = channel_type(*reader, channel);
      if (!type.empty() && type != w.type)
        throw InputError(file, channel.topic, 0, "the channel has type '" + type + "', expected '" + w.type + "'");
      if (channel.message_encoding != "cdr")
        throw InputError(file, channel.topic, 0,
                         "the channel has message encoding '" + channel.message_encoding + "', expected 'cdr'");
      return w.kind;
    }
    return Kind::Ignore;
  };

  mcap::Message m;
  while (reader->next(m)) {
    const mcap::Channel& channel = reader->channel(m.channel_id);
    ++counts[ros_topic(channel.topic)];
    auto found = kinds.find(m.channel_id);
    if (found == kinds.end()) found = kinds.emplace(m.channel_id, kind_of(channel)).first;
    if (found->second == Kind::Ignore) continue;
    auto bad_payload = [&](const char* type) {
      return InputError(file, channel.topic, 0,
                        "the message at byte offset " + std::to_string(reader->message_offset()) +
                            " does not decode as " + type + " (CDR)");
    };
    switch (found->second) {
      case Kind::Tracking: {
        msg::TrackingStatus t;
        if (!decode_cdr<msg::TrackingStatusPubSubType>(m.data, t)) throw bad_payload("TrackingStatus");
        TrackRaw r{};
        r.stamp = seconds(t.header().stamp());
        r.log_time = m.log_time * 1e-9;
        r.path_id = t.path_id();
        r.sample = {r.stamp, t.x_e(), t.y_e(), t.psi_e(), t.s(), t.u_tilde_v(), t.u_tilde_w(), t.cost_rate()};
        r.x_d = t.x_d();
        r.y_d = t.y_d();
        r.psi_d = t.psi_d();
        tracking.push_back(r);
        break;
      }
      case Kind::Command: {
        msg::ControlCommand c;
        if (!decode_cdr<msg::ControlCommandPubSubType>(m.data, c)) throw bad_payload("ControlCommand");
        // The state stamp is the step the command is for (lockstep key); older writers may leave it 0.
        const double state = seconds(c.state_stamp());
        commands.push_back({state != 0.0 ? state : seconds(c.header().stamp()), m.log_time * 1e-9, c.u_v(), c.u_w(),
                            c.controller(), c.episode()});
        break;
      }
      case Kind::Path: {
        msg::Path p;
        if (!decode_cdr<msg::PathPubSubType>(m.data, p)) throw bad_payload("Path");
        paths.push_back(std::move(p));
        break;
      }
      case Kind::Truth: {
        msg::SimTruth s;
        if (!decode_cdr<msg::SimTruthPubSubType>(m.data, s)) throw bad_payload("SimTruth");
        truth.push_back({seconds(s.header().stamp()), m.log_time * 1e-9, s.episode(), s.x(), s.y(), s.z(),
                         s.altitude_command(), s.clipped_commands(), s.crashed()});
        break;
      }
      case Kind::Policy: {
        msg::Policy p;
        if (!decode_cdr<msg::PolicyPubSubType>(m.data, p)) throw bad_payload("Policy");
        policies[ros_topic(channel.topic)].push_back({p.version(), p.iteration(), p.weights()});
        break;
      }
      case Kind::Learner: {
        msg::LearnerStatus l;
        if (!decode_cdr<msg::LearnerStatusPubSubType>(m.data, l)) throw bad_payload("LearnerStatus");
        last_learner = l;
        ++learner_count;
        break;
      }
      case Kind::Ignore: break;
    }
  }

  // The policy history: this namespace's, else the first other namespace's (one shared policy).
  if (!policies.empty()) {
    auto chosen = policies.find(policy_topic);
    if (chosen == policies.end()) {
      chosen = policies.begin();
      run.notes.push_back("no " + policy_topic + "; the weight history is from " + chosen->first);
    }
    run.policy_topic = chosen->first;
    auto& history = chosen->second;
    sort_unique_by_time(history, [](const PolicyPoint& p) { return p.version; });
    run.policies = std::move(history);
  }
  run.training = run.policies.size() >= 2;
  if (last_learner) {
    std::ostringstream note;
    note << "learner: " << learner_count << " status messages; last: phase '" << last_learner->phase() << "', iteration "
         << last_learner->iteration() << ", policy version " << last_learner->policy_version() << ", ||dW|| "
         << last_learner->delta_w() << ", samples received " << last_learner->samples_received() << ", dropped "
         << last_learner->samples_dropped();
    if (last_learner->condition_number() > 0) note << ", condition number " << last_learner->condition_number();
    run.notes.push_back(note.str());
  }

  auto topics_text = [&] {
    std::ostringstream out;
    bool first = true;
    for (const auto& [topic, n] : counts) {
      out << (first ? "" : ", ") << topic << " (" << n << ")";
      first = false;
    }
    return counts.empty() ? std::string("no messages at all") : "messages on " + out.str();
  };
  if (tracking.empty()) {
    if (!run.policies.empty() || last_learner) return run;  // a learning recording: the weight history only
    throw InputError(file, tracking_topic, 0,
                     "no messages on " + tracking_topic + " (and no policy history on " + policy_topic +
                         "); the recording has " + topics_text() + " — wrong --ns?");
  }
  if (run.training) {
    run.notes.push_back("training run: the policy changed " + std::to_string(run.policies.size() - 1) +
                        " times during the recording, so no flight metrics");
    return run;
  }
  if (commands.empty())
    throw InputError(file, command_topic, 0, "no messages on " + command_topic + " (needed with " + tracking_topic +
                                                 "); the recording has " + topics_text());
  if (paths.empty())
    throw InputError(file, path_topic, 0, "no messages on " + path_topic + " (needed with " + tracking_topic +
                                              "); the recording has " + topics_text());
  run.has_flight = true;

  // Unstamped messages (every tracking stamp equal, e.g. 0): fall back to the receive times.
  if (tracking.size() > 1 && std::all_of(tracking.begin(), tracking.end(),
                                         [&](const TrackRaw& r) { return r.stamp == tracking.front().stamp; })) {
    run.notes.push_back("the tracking messages carry no time stamps: the recorder's receive times are used");
    for (auto& r : tracking) r.stamp = r.log_time;
    for (auto& c : commands) c.stamp = c.log_time;
    for (auto& t : truth) t.stamp = t.log_time;
  }

  // The episode to report: the last one commanded.
  sort_unique_by_time(commands, [](const CommandRaw& c) { return c.stamp; });
  run.episode = commands.back().episode;
  std::vector<std::uint32_t> episodes;
  for (const auto& c : commands)
    if (std::find(episodes.begin(), episodes.end(), c.episode) == episodes.end()) episodes.push_back(c.episode);
  run.episodes_seen = episodes.size();
  double start = -std::numeric_limits<double>::infinity();
  if (episodes.size() > 1) {
    start = std::numeric_limits<double>::infinity();
    for (const auto& c : commands)
      if (c.episode == run.episode) start = std::min(start, c.stamp);
    run.notes.push_back("the recording holds " + std::to_string(episodes.size()) + " episodes; reported: episode " +
                        std::to_string(run.episode) + " (the last)");
  }

  sort_unique_by_time(tracking, [](const TrackRaw& r) { return r.stamp; });
  tracking.erase(std::remove_if(tracking.begin(), tracking.end(), [&](const TrackRaw& r) { return r.stamp < start; }),
                 tracking.end());
  if (tracking.empty())
    throw InputError(file, tracking_topic, 0, "no tracking sample in episode " + std::to_string(run.episode));
  run.start_stamp = tracking.front().stamp;
  const double t0 = run.start_stamp;

  for (const auto& r : tracking) {
    metrics::TrackingSample k = r.sample;
    k.t = r.stamp - t0;
    run.data.tracking.push_back(k);
  }

  std::map<std::string, std::size_t> controller_votes;
  for (const auto& c : commands) {
    if (c.episode != run.episode) continue;
    run.data.commands.push_back({c.stamp - t0, c.u_v, c.u_w});
    run.commands.push_back({c.stamp - t0, c.u_v, c.u_w});
    if (!c.controller.empty() && c.controller != "safe") ++controller_votes[c.controller];
  }
  for (const auto& [name, votes] : controller_votes)
    if (run.controller.empty() || votes > controller_votes[run.controller]) run.controller = name;
  if (run.controller.empty()) run.controller = commands.back().controller;

  // The path the VTP ran on: the most frequent path_id of the samples; its last message.
  std::map<std::uint32_t, std::size_t> path_votes;
  for (const auto& r : tracking) ++path_votes[r.path_id];
  std::uint32_t path_id = path_votes.begin()->first;
  for (const auto& [id, votes] : path_votes)
    if (votes > path_votes[path_id]) path_id = id;
  const msg::Path* path = nullptr;
  for (const auto& p : paths)
    if (p.path_id() == path_id) path = &p;
  if (!path) {
    path = &paths.back();
    run.notes.push_back("no Path message with the tracked path_id " + std::to_string(path_id) + "; used path_id " +
                        std::to_string(path->path_id()));
  }
  RecordedPath rp;
  rp.path_id = path->path_id();
  rp.closed = path->closed();
  rp.length = path->length();
  rp.v_d = path->v_d();
  rp.box = InputBox{path->box().v_min(), path->box().v_max(), path->box().w_max()};
  for (const auto& s : path->samples()) {
    rp.x.push_back(s.x());
    rp.y.push_back(s.y());
    rp.profile.s.push_back(s.s());
    rp.profile.kappa.push_back(s.kappa());
  }
  rp.profile.length = std::max(rp.length, rp.profile.s.empty() ? 0.0 : rp.profile.s.back());
  rp.profile.closed = rp.closed;
  try {
    rp.profile.validate();
  } catch (const std::invalid_argument& e) {
    run.notes.push_back(std::string("the path samples are unusable for curvature changes (") + e.what() + ")");
    rp.profile = {};
  }
  if (rp.profile.s.empty() && !path->samples().empty()) rp.profile.length = rp.length;
  if (!rp.box.validation_error().empty())
    run.notes.push_back("the path's input box is invalid: " + rp.box.validation_error());
  run.data.box = rp.box;
  run.data.path = rp.profile;
  run.path = std::move(rp);

  // Truth: the reported episode's samples (or, if its numbering differs, those from the start on).
  if (!truth.empty()) {
    sort_unique_by_time(truth, [](const TruthRaw& s) { return s.stamp; });
    const bool by_episode =
        std::any_of(truth.begin(), truth.end(), [&](const TruthRaw& s) { return s.episode == run.episode; });
    std::size_t first = truth.size(), last = truth.size();
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const bool in = by_episode ? truth[i].episode == run.episode && truth[i].stamp >= start : truth[i].stamp >= start;
      if (!in) continue;
      if (first == truth.size()) first = i;
      last = i;
      run.trajectory.push_back({truth[i].x, truth[i].y});
      run.trajectory_t.push_back(truth[i].stamp - t0);
      run.data.altitude.push_back({truth[i].stamp - t0, truth[i].z, truth[i].z_command});
      if (truth[i].crashed && !run.data.crash_time) run.data.crash_time = truth[i].stamp - t0;
    }
    if (first < truth.size()) {
      // The sim's counter runs since it started: count what it added during this run.
      const std::uint64_t before = first > 0 ? truth[first - 1].clipped : 0;
      const std::uint64_t end = truth[last].clipped;
      run.data.sim_clipped_commands = end >= before ? end - before : end;
      run.trajectory_from_truth = true;
    }
  }
  // Gaps: missing steps of the per-step topics (best effort, realtime, a late recorder).
  auto times = [](const auto& v, auto f) {
    std::vector<double> t;
    t.reserve(v.size());
    for (const auto& x : v) t.push_back(f(x));
    return t;
  };
  run.gaps[tracking_topic] =
      metrics::find_gaps(times(run.data.tracking, [](const metrics::TrackingSample& k) { return k.t; }));
  run.gaps[command_topic] = metrics::find_gaps(times(run.commands, [](const CommandPoint& c) { return c.t; }));
  if (!run.trajectory_t.empty()) {
    metrics::Gaps& g = run.gaps[truth_topic] = metrics::find_gaps(run.trajectory_t);
    // A recorder that matched the sim late (or lost it early) holds the truth of part of the run
    // only: the steps the loop flew (its commands) before the first or after the last truth sample
    // are gaps too, not a shorter run.
    const auto [first, last] = std::minmax_element(run.trajectory_t.begin(), run.trajectory_t.end());
    std::vector<double> flown = times(run.commands, [](const CommandPoint& c) { return c.t; });
    if (!flown.empty() && g.step > 0.0) {
      const auto [flown_first, flown_last] = std::minmax_element(flown.begin(), flown.end());
      // (gap start, gap length): the head before the first truth sample, the tail after the last.
      for (const auto& [start, missed] :
           {std::pair{*flown_first, *first - *flown_first}, std::pair{*last, *flown_last - *last}})
        if (metrics::is_gap(g, missed)) {
          ++g.gaps;
          g.missing += static_cast<std::size_t>(std::lround(missed / g.step));
          g.gap_time += missed;
          if (missed > g.longest) {
            g.longest = missed;
            g.longest_start = start;
          }
        }
    }
  }
  for (const auto& [topic, g] : run.gaps)
    if (g.gaps > 0)
      run.notes.push_back(topic + ": " + std::to_string(g.gaps) + " gaps, about " + std::to_string(g.missing) + " of " +
                          std::to_string(g.samples + g.missing) +
                          " samples missing (the figures break their lines there)");
  if (run.data.crash_time) {
    std::ostringstream note;
    note << "the vehicle CRASHED (reached the sim's floor_altitude) at t = " << *run.data.crash_time << " s";
    run.notes.push_back(note.str());
  }
  if (!run.trajectory_from_truth) {
    run.notes.push_back("no " + truth_topic + " in the run: the trajectory is rebuilt from the VTP and (x_e, y_e), "
                        "and the sim's clipping count is unknown");
    for (const auto& r : tracking) {
      const double c = std::cos(r.psi_d), s = std::sin(r.psi_d);
      run.trajectory.push_back({r.x_d + c * r.sample.x_e - s * r.sample.y_e, r.y_d + s * r.sample.x_e + c * r.sample.y_e});
      run.trajectory_t.push_back(r.stamp - t0);
    }
  }
  return run;
}

}  // namespace curvetrack::report
