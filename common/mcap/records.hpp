// The MCAP records curvetrack reads and writes (https://mcap.dev/spec, major version 0), and their
// little-endian serialization. Shared by the writer, the readers and recover(); usable on its own
// to build or inspect single records in tests.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace curvetrack::mcap {

enum class Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

// "Header", "Chunk", ... or "opcode 0x42" for one we do not know.
std::string opcode_name(std::uint8_t opcode);

// The 8 bytes an MCAP file starts and ends with.
constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
// Every record starts with a 1-byte opcode and a uint64 content length.
constexpr std::size_t kRecordPrefixSize = 9;
// A Footer record, prefix included: with the closing magic after it, the fixed-size tail of a file.
constexpr std::size_t kFooterContentSize = 8 + 8 + 4;
constexpr std::size_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;

struct Header {
  std::string profile;  // "" for curvetrack recordings: plain OMG IDL + CDR, not the "ros2" profile
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;  // never 0 in a file
  std::string name;      // e.g. "curvetrack_msgs::msg::Path" (omgidl: the IDL struct)
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // bytes (for omgidl: the self-contained IDL text)

  bool operator==(const Schema& o) const { return id == o.id && name == o.name && encoding == o.encoding && data == o.data; }
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  // 0: no schema
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;

  bool operator==(const Channel& o) const
  {
    return id == o.id && schema_id == o.schema_id && topic == o.topic && message_encoding == o.message_encoding &&
           metadata == o.metadata;
  }
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // [ns] when it was recorded (receive time)
  std::uint64_t publish_time = 0;  // [ns] when it was published (source timestamp)
  std::vector<std::uint8_t> data;  // the payload as received (for CDR: with its 4-byte encapsulation header)
};

// The fixed part of a Chunk record, before its records field.
struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  // 0: not computed
  std::string compression;             // "" (none), "lz4", "zstd"
  std::uint64_t records_size = 0;      // bytes of the (possibly compressed) records field
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  // (log_time, offset of the Message record from the start of the uncompressed chunk records)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;  // file offset of the Chunk record
  std::uint64_t chunk_length = 0;        // whole record, prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> file offset of its MessageIndex
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

struct DataEnd {
  std::uint32_t data_section_crc = 0;
};

struct Footer {
  std::uint64_t summary_start = 0;         // 0: no summary section
  std::uint64_t summary_offset_start = 0;  // 0: no summary offset section
  std::uint32_t summary_crc = 0;           // 0: not computed
};

// --- Serialization: each append_* adds one whole record (prefix included) to out. ---
void append_record(std::vector<std::uint8_t>& out, const Header& record);
void append_record(std::vector<std::uint8_t>& out, const Schema& record);
void append_record(std::vector<std::uint8_t>& out, const Channel& record);
void append_record(std::vector<std::uint8_t>& out, const Message& record);
void append_message_record(std::vector<std::uint8_t>& out, std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time, std::uint64_t publish_time, const void* data, std::size_t size);
void append_record(std::vector<std::uint8_t>& out, const MessageIndex& record);
void append_record(std::vector<std::uint8_t>& out, const ChunkIndex& record);
void append_record(std::vector<std::uint8_t>& out, const Statistics& record);
void append_record(std::vector<std::uint8_t>& out, const SummaryOffset& record);
void append_record(std::vector<std::uint8_t>& out, const DataEnd& record);
void append_record(std::vector<std::uint8_t>& out, const Footer& record);
// A Chunk record's prefix and fixed fields; the records_size bytes of records follow it.
void append_chunk_prefix(std::vector<std::uint8_t>& out, const ChunkHeader& header);

// --- Parsing of one record's content (without its 9-byte prefix). content_offset is the file
// offset of the content, so errors name the right byte; file names the file in the message.
// Malformed content throws FormatError(Corrupt). Fields past the ones we know are ignored (the
// spec lets records grow at the end). ---
struct ParseContext {
  std::uint64_t content_offset = 0;
  const std::string* file = nullptr;
};
Header parse_header(const std::uint8_t* content, std::size_t size, const ParseContext& where);
Schema parse_schema(const std::uint8_t* content, std::size_t size, const ParseContext& where);
Channel parse_channel(const std::uint8_t* content, std::size_t size, const ParseContext& where);
Message parse_message(const std::uint8_t* content, std::size_t size, const ParseContext& where);
// The fixed fields of a Chunk record; *records_field_offset (if given) receives the offset of the
// records bytes from the start of content.
ChunkHeader parse_chunk_header(const std::uint8_t* content, std::size_t size, const ParseContext& where,
                               std::size_t* records_field_offset = nullptr);
MessageIndex parse_message_index(const std::uint8_t* content, std::size_t size, const ParseContext& where);
ChunkIndex parse_chunk_index(const std::uint8_t* content, std::size_t size, const ParseContext& where);
Statistics parse_statistics(const std::uint8_t* content, std::size_t size, const ParseContext& where);
SummaryOffset parse_summary_offset(const std::uint8_t* content, std::size_t size, const ParseContext& where);
DataEnd parse_data_end(const std::uint8_t* content, std::size_t size, const ParseContext& where);
Footer parse_footer(const std::uint8_t* content, std::size_t size, const ParseContext& where);

// Little-endian helpers for code that patches or peeks at raw bytes.
std::uint64_t load_u64(const std::uint8_t* p);
std::uint32_t load_u32(const std::uint8_t* p);
std::uint16_t load_u16(const std::uint8_t* p);

}  // namespace curvetrack::mcap
