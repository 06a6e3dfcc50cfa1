#include "mcap/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace curvetrack::mcap {

void WriterOptions::validate() const
{
  if (chunk_size < 64 || chunk_size > (1ull << 30))
    throw std::invalid_argument("mcap writer: chunk_size must be in [64 B, 1 GiB], got " + std::to_string(chunk_size));
}

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options))
{
  options_.validate();
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot create MCAP file " + path_);
  chunk_records_.reserve(options_.chunk_size + 4096);
  std::vector<std::uint8_t> start(kMagic.begin(), kMagic.end());
  append_record(start, Header{options_.profile, options_.library});
  try {
    write_bytes(start.data(), start.size());
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

Writer::~Writer()
{
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() reports errors to callers that want them.
  }
  if (fd_ >= 0) ::close(fd_);
}

void Writer::fail_if_closed(const char* what) const
{
  if (fd_ < 0) throw std::logic_error(std::string("mcap writer: ") + what + " after close() of " + path_);
}

void Writer::write_bytes(const void* data, std::size_t size, bool update_data_crc)
{
  if (in_data_section_ && update_data_crc) data_crc_.update(data, size);
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      // The file no longer matches our offsets: stop writing rather than produce garbage.
      ::close(fd_);
      fd_ = -1;
      throw std::system_error(err, std::generic_category(), "writing MCAP file " + path_);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  offset_ += size;
  stats_.bytes_written = offset_;
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data)
{
  std::lock_guard<std::mutex> lock(mutex_);
  fail_if_closed("add_schema()");
  for (const auto& s : schemas_)
    if (s.name == name && s.encoding == encoding && s.data == data) return s.id;
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::invalid_argument("mcap writer: too many schemas (65535 at most)");
  Schema schema{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  std::vector<std::uint8_t> record;
  append_record(record, schema);
  write_bytes(record.data(), record.size());
  schemas_.push_back(std::move(schema));
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata)
{
  std::lock_guard<std::mutex> lock(mutex_);
  fail_if_closed("add_channel()");
  if (schema_id > schemas_.size())
    throw std::invalid_argument("mcap writer: channel '" + topic + "' refers to unknown schema id " +
                                std::to_string(schema_id));
  for (const auto& c : channels_)
    if (c.schema_id == schema_id && c.topic == topic && c.message_encoding == message_encoding && c.metadata == metadata)
      return c.id;
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max())
    throw std::invalid_argument("mcap writer: too many channels (65535 at most)");
  Channel channel{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata};
  std::vector<std::uint8_t> record;
  append_record(record, channel);
  // Straight into the data section, ahead of the open chunk that will use it: a channel is on disk
  // before any of its messages.
  write_bytes(record.data(), record.size());
  channels_.push_back(std::move(channel));
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, const void* data, std::size_t size)
{
  std::lock_guard<std::mutex> lock(mutex_);
  fail_if_closed("write()");
  if (channel_id == 0 || channel_id > channels_.size())
    throw std::invalid_argument("mcap writer: message on unknown channel id " + std::to_string(channel_id));
  if (size > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("mcap writer: message larger than 4 GiB");

  if (!chunk_records_.empty() && options_.max_chunk_duration_ns > 0) {
    const auto start = std::min(chunk_start_time_, log_time);
    const auto end = std::max(chunk_end_time_, log_time);
    if (end - start > options_.max_chunk_duration_ns) finish_chunk();
  }
  if (chunk_records_.empty()) {
    chunk_start_time_ = log_time;
    chunk_end_time_ = log_time;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  if (stats_.message_count == 0) {
    message_start_time_ = log_time;
    message_end_time_ = log_time;
  } else {
    message_start_time_ = std::min(message_start_time_, log_time);
    message_end_time_ = std::max(message_end_time_, log_time);
  }

  chunk_message_index_[channel_id].emplace_back(log_time, chunk_records_.size());
  append_message_record(chunk_records_, channel_id, sequence, log_time, publish_time, data, size);
  ++stats_.message_count;
  stats_.message_bytes += size;
  ++stats_.channel_message_counts[channel_id];

  if (chunk_records_.size() >= options_.chunk_size) finish_chunk();
}

void Writer::write(const Message& m)
{
  write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
}

void Writer::finish_chunk()
{
  if (chunk_records_.empty()) return;
  ChunkHeader header;
  header.message_start_time = chunk_start_time_;
  header.message_end_time = chunk_end_time_;
  header.uncompressed_size = chunk_records_.size();
  header.uncompressed_crc = crc32(chunk_records_.data(), chunk_records_.size());
  header.compression = "";
  header.records_size = chunk_records_.size();
  std::vector<std::uint8_t> prefix;
  append_chunk_prefix(prefix, header);

  ChunkIndex index;
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = offset_;
  index.chunk_length = prefix.size() + chunk_records_.size();
  index.compression = header.compression;
  index.compressed_size = chunk_records_.size();
  index.uncompressed_size = chunk_records_.size();

  std::vector<std::uint8_t> message_indexes;
  const std::uint64_t indexes_start = index.chunk_start_offset + index.chunk_length;
  for (auto& [channel_id, entries] : chunk_message_index_) {
    // Listener threads may deliver slightly out of log-time order; readers expect sorted indexes.
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    index.message_index_offsets[channel_id] = indexes_start + message_indexes.size();
    MessageIndex record{channel_id, std::move(entries)};
    append_record(message_indexes, record);
  }
  index.message_index_length = message_indexes.size();

  write_bytes(prefix.data(), prefix.size());
  // The records are hashed once: their chunk CRC is folded into the data-section CRC.
  data_crc_.append(header.uncompressed_crc, chunk_records_.size());
  write_bytes(chunk_records_.data(), chunk_records_.size(), /*update_data_crc=*/false);
  write_bytes(message_indexes.data(), message_indexes.size());
  if (options_.fsync) ::fsync(fd_);

  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_records_.clear();
  chunk_message_index_.clear();
}

void Writer::flush()
{
  std::lock_guard<std::mutex> lock(mutex_);
  fail_if_closed("flush()");
  finish_chunk();
}

void Writer::close()
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) return;
  finish_chunk();

  std::vector<std::uint8_t> data_end;
  append_record(data_end, DataEnd{data_crc_.value()});
  write_bytes(data_end.data(), data_end.size());
  in_data_section_ = false;

  // Summary: records grouped by opcode, each group indexed by a SummaryOffset record.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  std::vector<SummaryOffset> groups;
  auto group = [&](Opcode opcode, auto&& emit) {
    const std::size_t start = summary.size();
    emit();
    if (summary.size() > start)
      groups.push_back({static_cast<std::uint8_t>(opcode), summary_start + start, summary.size() - start});
  };
  group(Opcode::Schema, [&] {
    for (const auto& s : schemas_) append_record(summary, s);
  });
  group(Opcode::Channel, [&] {
    for (const auto& c : channels_) append_record(summary, c);
  });
  group(Opcode::Statistics, [&] {
    Statistics st;
    st.message_count = stats_.message_count;
    st.schema_count = static_cast<std::uint16_t>(schemas_.size());
    st.channel_count = static_cast<std::uint32_t>(channels_.size());
    st.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
    st.message_start_time = stats_.message_count ? message_start_time_ : 0;
    st.message_end_time = stats_.message_count ? message_end_time_ : 0;
    st.channel_message_counts = stats_.channel_message_counts;
    // Every channel is listed, silent ones with 0, so tools show what was subscribed.
    for (const auto& c : channels_) st.channel_message_counts.emplace(c.id, 0);
    append_record(summary, st);
  });
  group(Opcode::ChunkIndex, [&] {
    for (const auto& ci : chunk_indexes_) append_record(summary, ci);
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& g : groups) append_record(summary, g);

  // The summary CRC covers the summary, the summary offsets and the Footer up to summary_crc.
  Footer footer{summary_start, summary_offset_start, 0};
  std::vector<std::uint8_t> tail;
  append_record(tail, footer);
  Crc32 summary_crc;
  summary_crc.update(summary.data(), summary.size());
  summary_crc.update(tail.data(), tail.size() - 4);
  footer.summary_crc = summary_crc.value();
  tail.clear();
  append_record(tail, footer);
  tail.insert(tail.end(), kMagic.begin(), kMagic.end());

  write_bytes(summary.data(), summary.size());
  write_bytes(tail.data(), tail.size());
  if (options_.fsync) ::fsync(fd_);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw std::system_error(errno, std::generic_category(), "closing MCAP file " + path_);
}

bool Writer::is_open() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return fd_ >= 0;
}

WriterStatistics Writer::statistics() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace curvetrack::mcap
