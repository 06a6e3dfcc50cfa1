#include "replay/replay_plan.hpp"

#include <cmath>
#include <stdexcept>

#include "curvetrack_msgs/type_names.hpp"
#include "mcap/channel_metadata.hpp"
#include "names/names.hpp"
#include "recorder/recording_writer.hpp"

namespace curvetrack::replay {

std::vector<ReplayChannel> plan_channels(const mcap::Summary& summary, const recorder::TopicFilter& filter)
{
  std::vector<ReplayChannel> out;
  for (const auto& [id, channel] : summary.channels) {
    const std::string where = "channel " + std::to_string(id) + " (" + channel.topic + ")";
    if (const std::string why = names::topic_name_error(channel.topic); !why.empty() || channel.topic[0] != '/')
      throw std::invalid_argument(where + ": not an absolute ROS 2 topic name" + (why.empty() ? "" : ": " + why));
    if (!filter.accepts(channel.topic)) continue;
    if (channel.message_encoding != "cdr")
      throw std::invalid_argument(where + ": message encoding '" + channel.message_encoding + "' is not cdr");
    ReplayChannel r;
    r.id = id;
    r.topic = channel.topic;
    if (const auto s = summary.schemas.find(channel.schema_id); s != summary.schemas.end()) r.type_name = s->second.name;
    if (r.type_name.empty()) {
      const auto m = channel.metadata.find(mcap::channel_metadata::kDdsType);
      if (m != channel.metadata.end()) r.type_name = m->second;
    }
    if (r.type_name.empty()) throw std::invalid_argument(where + ": no schema name or dds_type metadata gives its DDS type");
    r.type_name = curvetrack_msgs::dds_type_name(r.type_name);
    try {
      r.qos = recorder::qos_from_metadata(channel.metadata);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    if (summary.statistics) {
      const auto c = summary.statistics->channel_message_counts.find(id);
      if (c != summary.statistics->channel_message_counts.end()) r.message_count = c->second;
    }
    out.push_back(std::move(r));
  }
  return out;
}

ReplaySchedule::ReplaySchedule(double rate) : rate_(rate)
{
  if (!std::isfinite(rate) || rate < 0.0)
    throw std::invalid_argument("rate must be a finite number >= 0 (0: as fast as possible)");
}

std::chrono::nanoseconds ReplaySchedule::due(std::uint64_t log_time)
{
  if (!started_) {
    started_ = true;
    first_ = log_time;
  }
  if (rate_ == 0.0 || log_time <= first_) return std::chrono::nanoseconds(0);
  return std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(log_time - first_) / rate_));
}

}  // namespace curvetrack::replay
