#include "recorder/recording_writer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "curvetrack_msgs/idl_text.hpp"
#include "curvetrack_msgs/msg_text.hpp"
#include "curvetrack_msgs/type_names.hpp"
#include "mcap/channel_metadata.hpp"

namespace curvetrack::recorder {

namespace meta = mcap::channel_metadata;

const char* schema_encoding_name(SchemaEncoding encoding)
{
  return encoding == SchemaEncoding::kRos2Msg ? "ros2msg" : "omgidl";
}

SchemaEncoding parse_schema_encoding(const std::string& name)
{
  if (name == "omgidl") return SchemaEncoding::kOmgIdl;
  if (name == "ros2msg") return SchemaEncoding::kRos2Msg;
  throw std::invalid_argument("'" + name + "' is neither omgidl nor ros2msg");
}

namespace {

// rmw's enum values (rmw/types.h): what rosbag2 before Jazzy writes and every rosbag2 reads.
constexpr int kRmwHistoryKeepLast = 1;
constexpr int kRmwHistoryKeepAll = 2;
constexpr int kRmwReliabilityReliable = 1;
constexpr int kRmwReliabilityBestEffort = 2;
constexpr int kRmwDurabilityTransientLocal = 1;
constexpr int kRmwDurabilityVolatile = 2;
constexpr int kRmwLivelinessAutomatic = 1;

// RMW_DURATION_INFINITE: INT64_MAX ns as {sec, nsec}. Our writers keep Fast DDS' defaults (no
// deadline, no lifespan, automatic liveliness with an infinite lease).
YAML::Node infinite_duration()
{
  YAML::Node d;
  d["sec"] = 9223372036LL;
  d["nsec"] = 854775807LL;
  return d;
}

}  // namespace

std::string offered_qos_profiles(const std::vector<dds::QosPreset>& offered)
{
  YAML::Node list(YAML::NodeType::Sequence);
  for (const dds::QosPreset& q : offered) {
    YAML::Node p;
    p["history"] = q.keep_all ? kRmwHistoryKeepAll : kRmwHistoryKeepLast;
    p["depth"] = q.depth;
    p["reliability"] =
        q.reliability == dds::QosPreset::Reliability::kReliable ? kRmwReliabilityReliable : kRmwReliabilityBestEffort;
    p["durability"] = q.durability == dds::QosPreset::Durability::kTransientLocal ? kRmwDurabilityTransientLocal
                                                                                  : kRmwDurabilityVolatile;
    p["deadline"] = infinite_duration();
    p["lifespan"] = infinite_duration();
    p["liveliness"] = kRmwLivelinessAutomatic;
    p["liveliness_lease_duration"] = infinite_duration();
    p["avoid_ros_namespace_conventions"] = false;
    list.push_back(p);
  }
  return YAML::Dump(list);
}

std::map<std::string, std::string> channel_metadata(const std::string& dds_topic, const std::string& type_name,
                                                    const dds::QosPreset& qos)
{
  return {
      {meta::kDdsTopic, dds_topic},
      {meta::kDdsType, type_name},
      {meta::kReliability, qos.reliability == dds::QosPreset::Reliability::kReliable ? "reliable" : "best_effort"},
      {meta::kDurability, qos.durability == dds::QosPreset::Durability::kTransientLocal ? "transient_local" : "volatile"},
      {meta::kHistory, "keep_last"},
      {meta::kDepth, std::to_string(qos.depth)},
  };
}

dds::QosPreset qos_from_metadata(const std::map<std::string, std::string>& metadata)
{
  dds::QosPreset q = dds::QosPreset::reliable(10);
  auto get = [&](const char* key) -> const std::string* {
    const auto it = metadata.find(key);
    return it == metadata.end() ? nullptr : &it->second;
  };
  if (const std::string* v = get(meta::kReliability)) {
    if (*v == "reliable") q.reliability = dds::QosPreset::Reliability::kReliable;
    else if (*v == "best_effort") q.reliability = dds::QosPreset::Reliability::kBestEffort;
    else throw std::invalid_argument("channel metadata reliability '" + *v + "' is neither reliable nor best_effort");
  }
  if (const std::string* v = get(meta::kDurability)) {
    if (*v == "volatile") q.durability = dds::QosPreset::Durability::kVolatile;
    else if (*v == "transient_local" || *v == "transient" || *v == "persistent")
      q.durability = dds::QosPreset::Durability::kTransientLocal;
    else throw std::invalid_argument("channel metadata durability '" + *v + "' is not known");
  }
  if (const std::string* v = get(meta::kDepth)) {
    try {
      std::size_t used = 0;
      const long d = std::stol(*v, &used);
      if (used != v->size() || d < 1 || d > 100000) throw std::out_of_range(*v);
      q.depth = static_cast<std::int32_t>(d);
    } catch (const std::exception&) {
      throw std::invalid_argument("channel metadata depth '" + *v + "' is not an integer in [1, 100000]");
    }
  }
  return q;
}

namespace {
std::uint64_t wall_ns()
{
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}
}  // namespace

namespace {
mcap::WriterOptions writer_options(mcap::WriterOptions options, SchemaEncoding encoding)
{
  options.max_chunk_duration_ns = 0;  // time-based chunk ends: flush_older_than()
  if (encoding == SchemaEncoding::kRos2Msg) options.profile = "ros2";  // the registry's ros2 profile, whole
  return options;
}
}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const mcap::WriterOptions& options, SchemaEncoding encoding)
    : writer_(path, writer_options(options, encoding)), encoding_(encoding)
{
}

std::uint16_t RecordingWriter::add_topic(const std::string& topic, const std::string& dds_topic,
                                         const std::string& type_name, const dds::QosPreset& qos,
                                         const std::vector<dds::QosPreset>& offered)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const auto key = std::make_pair(topic, type_name);
  if (const auto it = channels_.find(key); it != channels_.end()) return it->second;
  std::map<std::string, std::string> metadata = channel_metadata(dds_topic, type_name, qos);
  std::uint16_t schema = 0;
  if (encoding_ == SchemaEncoding::kRos2Msg) {
    const std::string msg = curvetrack_msgs::ros2msg_schema(type_name);
    if (msg.empty()) throw std::invalid_argument("no .msg is known for type '" + type_name + "'");
    schema = writer_.add_schema(curvetrack_msgs::ros_type_name(type_name), "ros2msg", msg);
    metadata[meta::kOfferedQosProfiles] =
        offered_qos_profiles(offered.empty() ? std::vector<dds::QosPreset>{qos} : offered);
  } else {
    const std::string idl = curvetrack_msgs::self_contained_idl(type_name);
    if (idl.empty()) throw std::invalid_argument("no IDL is known for type '" + type_name + "'");
    schema = writer_.add_schema(curvetrack_msgs::idl_type_name(type_name), "omgidl", idl);
  }
  const std::uint16_t channel = writer_.add_channel(schema, topic, "cdr", metadata);
  channels_[key] = channel;
  counts_[channel] = TopicCounts{topic, type_name, 0, 0};
  return channel;
}

bool RecordingWriter::write(std::uint16_t channel, const std::uint8_t* data, std::size_t size, std::uint64_t log_time,
                            std::uint64_t publish_time)
{
  std::lock_guard<std::mutex> lock(mutex_);
  received_.fetch_add(1);
  TopicCounts& c = counts_.at(channel);
  ++c.received;
  try {
    // A reliable sample that needed a retransmission has a later reception time than the ones
    // delivered after it: keep log times in delivery order per channel, so log-time (indexed)
    // readers see each topic in the order it was received.
    std::uint64_t& last = last_log_time_[channel];
    log_time = std::max(log_time, last);
    last = log_time;
    writer_.write(channel, sequence_[channel]++, log_time, publish_time, data, size);
    ++c.written;
    written_.fetch_add(1);
    const mcap::WriterStatistics stats = writer_.statistics();
    if (stats.chunk_count != chunk_count_) {
      // The writer closes a chunk by size only (time is ours: flush_older_than), after appending
      // the message that filled it: everything written so far is on disk.
      chunk_count_ = stats.chunk_count;
      durable_ = stats.message_count;
      open_chunk_first_ns_ = 0;
    } else if (open_chunk_first_ns_ == 0) {
      open_chunk_first_ns_ = wall_ns();
    }
    return true;
  } catch (const std::exception& e) {
    last_error_ = e.what();
    return false;
  }
}

bool RecordingWriter::flush_older_than(std::uint64_t now_ns, std::uint64_t max_age_ns)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_chunk_first_ns_ == 0 || now_ns < open_chunk_first_ns_ + max_age_ns) return false;
  try {
    writer_.flush();
  } catch (const std::exception& e) {
    last_error_ = e.what();
    return false;
  }
  const mcap::WriterStatistics stats = writer_.statistics();
  chunk_count_ = stats.chunk_count;
  durable_ = stats.message_count;
  open_chunk_first_ns_ = 0;
  return true;
}

void RecordingWriter::close()
{
  std::lock_guard<std::mutex> lock(mutex_);
  writer_.close();
  durable_ = writer_.statistics().message_count;
  open_chunk_first_ns_ = 0;
}

std::vector<TopicCounts> RecordingWriter::counts() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicCounts> out;
  for (const auto& [id, c] : counts_) out.push_back(c);
  return out;
}

std::uint64_t RecordingWriter::durable() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return durable_;
}

std::string RecordingWriter::last_error() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

}  // namespace curvetrack::recorder
