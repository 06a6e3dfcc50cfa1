// An MCAP writer (https://mcap.dev/spec) for curvetrack recordings: chunked, indexed, CRC-checked.
//
// File layout: magic, Header, then in the data section each Schema and Channel record as soon as it
// is added and each Chunk of Message records (uncompressed) followed by its MessageIndex records;
// on close(): DataEnd (with the data-section CRC), the summary section (Schema and Channel copies,
// Statistics, ChunkIndex records), SummaryOffset records, Footer (with the summary CRC), magic.
//
// Durability: every Schema/Channel record and every completed chunk is written to the file
// (write(2), no user-space buffering) before the call that completed it returns, so a process
// killed with SIGKILL loses at most the messages of the open chunk: the rest stays readable by a
// streaming reader, and recover() turns it into a complete indexed file. Bound the loss by
// chunk_size and max_chunk_duration_ns, or call flush(). Surviving a power loss needs fsync too:
// set WriterOptions::fsync.
//
// Thread safety: every member function may be called from any thread at the same time (the
// recorder writes from DDS listener threads); messages land in the file in the order the calls
// take the internal lock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "mcap/crc32.hpp"
#include "mcap/records.hpp"

namespace curvetrack::mcap {

struct WriterOptions {
  std::string profile;                 // "" (plain OMG IDL + CDR), or "ros2" (ros2msg schemas, rosbag2's QoS)
  std::string library = "curvetrack";  // written in the Header, for debugging
  // A chunk is closed (and written out) once its records reach this many bytes.
  std::uint64_t chunk_size = 1u << 20;
  // ... or once its messages span more log time than this [ns] (0: no limit), so a quiet topic
  // does not sit in memory for minutes. Checked when a message is written.
  std::uint64_t max_chunk_duration_ns = 0;
  // fsync(2) after every chunk and at close (survives power loss; slower).
  bool fsync = false;

  // Throws std::invalid_argument: chunk_size must be in [64 B, 1 GiB].
  void validate() const;
};

// What has been written so far.
struct WriterStatistics {
  std::uint64_t message_count = 0;
  std::uint64_t chunk_count = 0;       // chunks written to the file (the open one not counted)
  std::uint64_t bytes_written = 0;     // file size so far
  std::uint64_t message_bytes = 0;     // sum of message payload sizes
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

class Writer {
 public:
  // Creates (truncates) path and writes the magic and Header. Throws std::invalid_argument for bad
  // options, std::system_error if the file cannot be created.
  explicit Writer(const std::string& path, WriterOptions options = {});
  // Closes the file (writing the summary) if close() was not called; errors are swallowed there,
  // so call close() to see them.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Registers a schema and returns its id (1, 2, ...); an identical schema returns the existing id.
  // For curvetrack types: name "curvetrack_msgs::msg::Path" (the IDL struct; the DDS type name
  // is in the channel metadata), encoding "omgidl", data the self-contained IDL text.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);

  // Registers a channel (a topic with one type and QoS) and returns its id (1, 2, ...); an identical
  // channel returns the existing id. schema_id 0 means no schema. Throws std::invalid_argument for an
  // unknown schema_id. metadata: see channel_metadata.hpp for the keys curvetrack uses.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  // Appends one message to the open chunk (the payload is copied). Times in ns: log_time = when it
  // was received, publish_time = its source timestamp. Throws std::invalid_argument for an unknown
  // channel, std::logic_error after close(), std::system_error if writing a completed chunk fails.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const void* data, std::size_t size);
  void write(const Message& message);

  // Writes the open chunk now (no-op if it is empty).
  void flush();

  // Writes the open chunk, DataEnd, the summary, Footer and magic, and closes the file. Idempotent.
  void close();

  bool is_open() const;
  const std::string& path() const { return path_; }
  WriterStatistics statistics() const;

 private:
  // To the file, updating the data CRC (unless the caller folds it in itself).
  void write_bytes(const void* data, std::size_t size, bool update_data_crc = true);
  void finish_chunk();
  void fail_if_closed(const char* what) const;

  const std::string path_;
  const WriterOptions options_;
  mutable std::mutex mutex_;
  int fd_ = -1;
  bool in_data_section_ = true;
  std::uint64_t offset_ = 0;  // bytes written to the file
  Crc32 data_crc_;  // of every byte before DataEnd

  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1

  // The open chunk.
  std::vector<std::uint8_t> chunk_records_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_message_index_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;

  // For the summary.
  std::vector<ChunkIndex> chunk_indexes_;
  WriterStatistics stats_;
  std::uint64_t message_start_time_ = 0;
  std::uint64_t message_end_time_ = 0;
};

}  // namespace curvetrack::mcap
