// One recording (an MCAP file written by curvetrack-recorder) read into what a report needs: the
// run's tracking, commands, true trajectory and path for the metrics (metrics/run_metrics.hpp) and
// figures, and the policy history of a training run.
//
// Topics (NS = the vehicle namespace, e.g. /uav1): NS/control/tracking, NS/control/command,
// NS/mission/path (needed for a flight), NS/sim/truth (optional: the trajectory then comes from
// the tracking errors and the sim's clipping count is unknown), NS/learning/policy and
// /learner/status (the weight history). Times are the messages' header stamps (sim time in
// lockstep), not the recorder's receive times.
//
// A recording with several episodes (resets) is reported on its last episode: tracking samples
// from that episode's first command on, commands and truth of that episode. A recording in which
// the policy version changes is a training run: weight history only, no flight metrics.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/input_box.hpp"
#include "metrics/gaps.hpp"
#include "metrics/run_metrics.hpp"

namespace curvetrack::report {

struct RecordedPath {
  std::uint32_t path_id = 0;
  bool closed = false;
  double length = 0.0;
  double v_d = 0.0;
  InputBox box;
  std::vector<double> x, y;        // the samples, for drawing
  metrics::PathProfile profile;    // s and kappa of the samples
};

struct CommandPoint {
  double t = 0.0;  // [s] since the run start (state_stamp)
  double u_v = 0.0;
  double u_w = 0.0;
};

struct PolicyPoint {
  std::uint32_t version = 0;
  std::uint32_t iteration = 0;
  std::vector<double> weights;
};

// Missing samples of a topic that should come once per step: a gap is a stamp difference above
// 1.5 x the median one (best-effort topics, realtime runs, a recorder that matched late):
// metrics::find_gaps with its default rule.
using TopicGaps = metrics::Gaps;

struct RecordedRun {
  std::string file;
  std::string ns;
  // Flight part: tracking, command and path were recorded.
  bool has_flight = false;
  bool training = false;          // the policy version changed during the recording
  std::string controller;         // most frequent ControlCommand.controller ("safe" aside)
  std::uint32_t episode = 0;      // the episode reported
  std::size_t episodes_seen = 0;
  double start_stamp = 0.0;       // [s] header stamp of the first tracking sample reported
  metrics::RunData data;          // times relative to start_stamp
  std::vector<CommandPoint> commands;                 // = data.commands, kept for plotting
  std::vector<std::array<double, 2>> trajectory;     // flown x, y [m]
  std::vector<double> trajectory_t;                  // their times (relative to start_stamp) [s]
  bool trajectory_from_truth = false;                 // else rebuilt from the VTP and x_e, y_e
  std::optional<RecordedPath> path;
  // Gaps per topic of the reported episode (control/tracking, control/command, sim/truth).
  std::map<std::string, TopicGaps> gaps;
  // Learning part.
  std::vector<PolicyPoint> policies;  // by version, one per version
  std::string policy_topic;
  std::vector<std::string> notes;     // assumptions made while reading, for the report
};

// Topic names for a namespace ("/uav1" -> "/uav1/control/tracking"; "/" -> "/control/tracking").
std::string topic_in(const std::string& ns, const std::string& relative);

// Reads file (every record, every CRC). Throws mcap::FormatError (names the file and byte offset)
// for a truncated or corrupt file, curvetrack::InputError (file, topic) for a file that cannot be
// opened, a channel of the wrong type, an undecodable message, or missing topics: a recording
// needs NS/control/tracking with NS/control/command and NS/mission/path, or a policy history.
RecordedRun read_recording(const std::string& file, const std::string& ns);

}  // namespace curvetrack::report
