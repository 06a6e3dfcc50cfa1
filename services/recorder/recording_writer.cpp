#include "recorder/recording_writer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "curvetrack_msgs/idl_text.hpp"
#include "curvetrack_msgs/type_names.hpp"
#include "mcap/channel_metadata.hpp"

namespace curvetrack::recorder {

namespace meta = mcap::channel_metadata;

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
mcap::WriterOptions size_chunks_only(mcap::WriterOptions options)
{
  options.max_chunk_duration_ns = 0;  // time-based chunk ends: flush_older_than()
  return options;
}
}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const mcap::WriterOptions& options)
    : writer_(path, size_chunks_only(options))
{
}

std::uint16_t RecordingWriter::add_topic(const std::string& topic, const std::string& dds_topic,
                                         const std::string& type_name, const dds::QosPreset& qos)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const auto key = std::make_pair(topic, type_name);
  if (const auto it = channels_.find(key); it != channels_.end()) return it->second;
  const std::string idl = curvetrack_msgs::self_contained_idl(type_name);
  if (idl.empty()) throw std::invalid_argument("no IDL is known for type '" + type_name + "'");
  const std::uint16_t schema = writer_.add_schema(curvetrack_msgs::idl_type_name(type_name), "omgidl", idl);
  const std::uint16_t channel = writer_.add_channel(schema, topic, "cdr", channel_metadata(dds_topic, type_name, qos));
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
