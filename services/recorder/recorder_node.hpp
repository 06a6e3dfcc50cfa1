// The recorder over DDS: watches discovery, subscribes (raw, without deserialising) every topic
// that passes the filter as soon as a writer for it appears — a vehicle started later is recorded
// too — with a QoS that matches its writers, and hands each sample to the RecordingWriter.
#pragma once

#include <chrono>
#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "dds/graph.hpp"
#include "dds/node.hpp"
#include "dds/raw_endpoint.hpp"
#include "recorder/recorder_params.hpp"
#include "recorder/recording_writer.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::recorder {

// The history depth the contract gives a topic (dds/topics.hpp: its entry's QoS), recorded in the
// channel metadata so that a replay re-creates an equivalent writer (DDS discovery does not
// announce depths). A topic not in the contract (by resolved name and DDS type name) gets the
// depth of the preset its writer's QoS looks like: transient_local 1 (latched), best effort 5
// (sensor), else 10 (reliable).
std::int32_t contract_depth(const std::string& topic, const std::string& dds_type, const dds::QosPreset& writer_qos);

// A file name for now: "recording-20260101-120000.mcap".
std::string default_output_name();

class RecorderNode {
 public:
  // Creates the output file. Throws std::system_error if it cannot.
  RecorderNode(dds::Node& node, const RecorderParams& params, std::ostream& log);
  ~RecorderNode();

  // Records until dds::Shutdown is requested, then closes the file and prints the counts.
  // Returns 0 if every received sample was written, 1 otherwise.
  int run();

  const RecordingWriter& writer() const { return *writer_; }

 private:
  void update_subscriptions();
  void report_progress(bool force);

  struct Recorded {
    std::unique_ptr<dds::RawSubscription> subscription;
    std::uint16_t channel = 0;
    size_t matched = 0;
  };

  dds::Node& node_;
  RecorderParams params_;
  std::ostream& log_;
  TopicFilter filter_;
  std::unique_ptr<RecordingWriter> writer_;
  std::unique_ptr<dds::Graph> graph_;
  std::string own_participant_;
  std::map<std::pair<std::string, std::string>, Recorded> recorded_;  // (topic, type)
  std::set<std::string> warned_;
  std::uint64_t reported_received_ = ~0ull;
  std::uint64_t reported_durable_ = ~0ull;
  std::chrono::steady_clock::time_point last_report_{};
};

}  // namespace curvetrack::recorder
