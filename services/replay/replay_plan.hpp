// What a replay republishes and when, from a recording's summary — no DDS here:
// the channels that pass the topic filter (with the DDS type and QoS they were recorded with), and
// the schedule that keeps the recorded spacing of log times, scaled by a rate.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "dds/qos.hpp"
#include "mcap/indexed_reader.hpp"
#include "recorder/topic_filter.hpp"

namespace curvetrack::replay {

struct ReplayChannel {
  std::uint16_t id = 0;
  std::string topic;      // ROS 2 name, e.g. "/uav1/state"
  // The DDS type name to publish under: from the schema name (the IDL struct), else the dds_type
  // metadata, in rmw's spelling (curvetrack_msgs::msg::dds_::Path_). So a recording made before the
  // contract took rmw's names (schema and dds_type both curvetrack_msgs::msg::Path) replays to
  // today's services; a name outside rmw's convention is kept as recorded.
  std::string type_name;
  dds::QosPreset qos;     // as recorded in the channel metadata
  std::uint64_t message_count = 0;  // from the statistics (0 if the file has none)
};

// The channels of summary that filter accepts, in id order. Throws std::invalid_argument naming
// the channel for one whose topic is not a valid ROS 2 name, whose type is unknown, or whose QoS
// metadata is malformed.
std::vector<ReplayChannel> plan_channels(const mcap::Summary& summary, const recorder::TopicFilter& filter);

// When each message is due, relative to the start of the replay: (log_time - first log time) /
// rate; rate 0 means as fast as possible (always due). Earlier-than-first times are due at once.
class ReplaySchedule {
 public:
  // Throws std::invalid_argument for a negative or non-finite rate.
  explicit ReplaySchedule(double rate);
  bool as_fast_as_possible() const { return rate_ == 0.0; }
  // Offset from the replay start at which a message with this log time is due.
  std::chrono::nanoseconds due(std::uint64_t log_time);

 private:
  double rate_;
  bool started_ = false;
  std::uint64_t first_ = 0;
};

}  // namespace curvetrack::replay
