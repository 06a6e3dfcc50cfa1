#include "mcap/records.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>

#include "mcap/format_error.hpp"

namespace curvetrack::mcap {

std::string opcode_name(std::uint8_t opcode)
{
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::Header: return "Header";
    case Opcode::Footer: return "Footer";
    case Opcode::Schema: return "Schema";
    case Opcode::Channel: return "Channel";
    case Opcode::Message: return "Message";
    case Opcode::Chunk: return "Chunk";
    case Opcode::MessageIndex: return "MessageIndex";
    case Opcode::ChunkIndex: return "ChunkIndex";
    case Opcode::Attachment: return "Attachment";
    case Opcode::AttachmentIndex: return "AttachmentIndex";
    case Opcode::Statistics: return "Statistics";
    case Opcode::Metadata: return "Metadata";
    case Opcode::MetadataIndex: return "MetadataIndex";
    case Opcode::SummaryOffset: return "SummaryOffset";
    case Opcode::DataEnd: return "DataEnd";
  }
  static const char* hex = "0123456789abcdef";
  return std::string("opcode 0x") + hex[opcode >> 4] + hex[opcode & 0xF];
}

std::uint64_t load_u64(const std::uint8_t* p)
{
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::uint32_t load_u32(const std::uint8_t* p)
{
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::uint16_t load_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

namespace {

// ----- writing -----

void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v) { out.push_back(v); }

void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v)
{
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v)
{
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void store_u32(std::uint8_t* p, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void store_u64(std::uint8_t* p, std::uint64_t v)
{
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint32_t checked_u32_length(std::size_t size, const char* what)
{
  if (size > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(std::string("MCAP ") + what + " is longer than 4 GiB");
  return static_cast<std::uint32_t>(size);
}

void put_bytes(std::vector<std::uint8_t>& out, const void* data, std::size_t size)
{
  const auto* p = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), p, p + size);
}

void put_string(std::vector<std::uint8_t>& out, const std::string& s)
{
  put_u32(out, checked_u32_length(s.size(), "string"));
  put_bytes(out, s.data(), s.size());
}

// Opens a record: writes the opcode and a length placeholder; returns where the content starts.
std::size_t begin_record(std::vector<std::uint8_t>& out, Opcode opcode)
{
  put_u8(out, static_cast<std::uint8_t>(opcode));
  put_u64(out, 0);
  return out.size();
}

void end_record(std::vector<std::uint8_t>& out, std::size_t content_start)
{
  store_u64(out.data() + content_start - 8, out.size() - content_start);
}

// Maps and arrays are prefixed by their byte length (uint32).
std::size_t begin_sized(std::vector<std::uint8_t>& out)
{
  put_u32(out, 0);
  return out.size();
}

void end_sized(std::vector<std::uint8_t>& out, std::size_t start, const char* what)
{
  store_u32(out.data() + start - 4, checked_u32_length(out.size() - start, what));
}

void put_string_map(std::vector<std::uint8_t>& out, const std::map<std::string, std::string>& map)
{
  const auto start = begin_sized(out);
  for (const auto& [key, value] : map) {
    put_string(out, key);
    put_string(out, value);
  }
  end_sized(out, start, "map");
}

void put_u16_u64_map(std::vector<std::uint8_t>& out, const std::map<std::uint16_t, std::uint64_t>& map)
{
  const auto start = begin_sized(out);
  for (const auto& [key, value] : map) {
    put_u16(out, key);
    put_u64(out, value);
  }
  end_sized(out, start, "map");
}

// ----- reading -----

// Reads fields from one record's content; running past its end means the record is malformed.
class FieldReader {
 public:
  FieldReader(const std::uint8_t* data, std::size_t size, const ParseContext& where, const char* record)
      : data_(data), size_(size), where_(where), record_(record)
  {
  }

  std::uint8_t u8(const char* field) { return *need(1, field); }
  std::uint16_t u16(const char* field) { return load_u16(need(2, field)); }
  std::uint32_t u32(const char* field) { return load_u32(need(4, field)); }
  std::uint64_t u64(const char* field) { return load_u64(need(8, field)); }

  std::string string(const char* field)
  {
    const std::uint32_t n = u32(field);
    const auto* p = need(n, field);
    return std::string(reinterpret_cast<const char*>(p), n);
  }

  std::map<std::string, std::string> string_map(const char* field)
  {
    FieldReader sub = sized(field);
    std::map<std::string, std::string> map;
    while (!sub.at_end()) {
      std::string key = sub.string(field);
      map[std::move(key)] = sub.string(field);
    }
    return map;
  }

  std::map<std::uint16_t, std::uint64_t> u16_u64_map(const char* field)
  {
    FieldReader sub = sized(field);
    std::map<std::uint16_t, std::uint64_t> map;
    while (!sub.at_end()) {
      const auto key = sub.u16(field);
      map[key] = sub.u64(field);
    }
    return map;
  }

  // A uint32-length-prefixed region, read by its own reader.
  FieldReader sized(const char* field)
  {
    const std::uint32_t n = u32(field);
    const std::size_t start = pos_;
    need(n, field);
    ParseContext sub_where = where_;
    sub_where.content_offset += start;
    return FieldReader(data_ + start, n, sub_where, record_);
  }

  bool at_end() const { return pos_ == size_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  const std::uint8_t* here() const { return data_ + pos_; }

 private:
  const std::uint8_t* need(std::uint64_t n, const char* field)
  {
    if (n > size_ - pos_) {
      throw FormatError(FormatError::Kind::Corrupt, where_.content_offset + pos_, where_.file ? *where_.file : "",
                        std::string("malformed ") + record_ + " record: field '" + field + "' needs " +
                            std::to_string(n) + " bytes, only " + std::to_string(size_ - pos_) + " left in the record");
    }
    const auto* p = data_ + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  ParseContext where_;
  const char* record_;
};

}  // namespace

// ----- serialization -----

void append_record(std::vector<std::uint8_t>& out, const Header& r)
{
  const auto start = begin_record(out, Opcode::Header);
  put_string(out, r.profile);
  put_string(out, r.library);
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const Schema& r)
{
  const auto start = begin_record(out, Opcode::Schema);
  put_u16(out, r.id);
  put_string(out, r.name);
  put_string(out, r.encoding);
  put_string(out, r.data);  // uint32-length-prefixed bytes: same layout as a string
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const Channel& r)
{
  const auto start = begin_record(out, Opcode::Channel);
  put_u16(out, r.id);
  put_u16(out, r.schema_id);
  put_string(out, r.topic);
  put_string(out, r.message_encoding);
  put_string_map(out, r.metadata);
  end_record(out, start);
}

void append_message_record(std::vector<std::uint8_t>& out, std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time, std::uint64_t publish_time, const void* data, std::size_t size)
{
  // One resize and direct stores: this is the recorder's hot path.
  const std::size_t start = out.size();
  out.resize(start + kRecordPrefixSize + 22 + size);
  std::uint8_t* p = out.data() + start;
  p[0] = static_cast<std::uint8_t>(Opcode::Message);
  store_u64(p + 1, 22 + static_cast<std::uint64_t>(size));
  p[9] = static_cast<std::uint8_t>(channel_id);
  p[10] = static_cast<std::uint8_t>(channel_id >> 8);
  store_u32(p + 11, sequence);
  store_u64(p + 15, log_time);
  store_u64(p + 23, publish_time);
  if (size > 0) std::memcpy(p + 31, data, size);
}

void append_record(std::vector<std::uint8_t>& out, const Message& r)
{
  append_message_record(out, r.channel_id, r.sequence, r.log_time, r.publish_time, r.data.data(), r.data.size());
}

void append_record(std::vector<std::uint8_t>& out, const MessageIndex& r)
{
  const auto start = begin_record(out, Opcode::MessageIndex);
  put_u16(out, r.channel_id);
  const auto array = begin_sized(out);
  for (const auto& [time, offset] : r.entries) {
    put_u64(out, time);
    put_u64(out, offset);
  }
  end_sized(out, array, "message index");
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const ChunkIndex& r)
{
  const auto start = begin_record(out, Opcode::ChunkIndex);
  put_u64(out, r.message_start_time);
  put_u64(out, r.message_end_time);
  put_u64(out, r.chunk_start_offset);
  put_u64(out, r.chunk_length);
  put_u16_u64_map(out, r.message_index_offsets);
  put_u64(out, r.message_index_length);
  put_string(out, r.compression);
  put_u64(out, r.compressed_size);
  put_u64(out, r.uncompressed_size);
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const Statistics& r)
{
  const auto start = begin_record(out, Opcode::Statistics);
  put_u64(out, r.message_count);
  put_u16(out, r.schema_count);
  put_u32(out, r.channel_count);
  put_u32(out, r.attachment_count);
  put_u32(out, r.metadata_count);
  put_u32(out, r.chunk_count);
  put_u64(out, r.message_start_time);
  put_u64(out, r.message_end_time);
  put_u16_u64_map(out, r.channel_message_counts);
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const SummaryOffset& r)
{
  const auto start = begin_record(out, Opcode::SummaryOffset);
  put_u8(out, r.group_opcode);
  put_u64(out, r.group_start);
  put_u64(out, r.group_length);
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const DataEnd& r)
{
  const auto start = begin_record(out, Opcode::DataEnd);
  put_u32(out, r.data_section_crc);
  end_record(out, start);
}

void append_record(std::vector<std::uint8_t>& out, const Footer& r)
{
  const auto start = begin_record(out, Opcode::Footer);
  put_u64(out, r.summary_start);
  put_u64(out, r.summary_offset_start);
  put_u32(out, r.summary_crc);
  end_record(out, start);
}

void append_chunk_prefix(std::vector<std::uint8_t>& out, const ChunkHeader& h)
{
  put_u8(out, static_cast<std::uint8_t>(Opcode::Chunk));
  const std::uint64_t fixed = 8 + 8 + 8 + 4 + 4 + h.compression.size() + 8;
  put_u64(out, fixed + h.records_size);
  put_u64(out, h.message_start_time);
  put_u64(out, h.message_end_time);
  put_u64(out, h.uncompressed_size);
  put_u32(out, h.uncompressed_crc);
  put_string(out, h.compression);
  put_u64(out, h.records_size);
}

// ----- parsing -----

Header parse_header(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Header");
  Header r;
  r.profile = in.string("profile");
  r.library = in.string("library");
  return r;
}

Schema parse_schema(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Schema");
  Schema r;
  r.id = in.u16("id");
  r.name = in.string("name");
  r.encoding = in.string("encoding");
  r.data = in.string("data");
  return r;
}

Channel parse_channel(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Channel");
  Channel r;
  r.id = in.u16("id");
  r.schema_id = in.u16("schema_id");
  r.topic = in.string("topic");
  r.message_encoding = in.string("message_encoding");
  r.metadata = in.string_map("metadata");
  return r;
}

Message parse_message(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Message");
  Message r;
  r.channel_id = in.u16("channel_id");
  r.sequence = in.u32("sequence");
  r.log_time = in.u64("log_time");
  r.publish_time = in.u64("publish_time");
  r.data.assign(in.here(), in.here() + in.remaining());
  return r;
}

ChunkHeader parse_chunk_header(const std::uint8_t* content, std::size_t size, const ParseContext& where,
                               std::size_t* records_field_offset)
{
  FieldReader in(content, size, where, "Chunk");
  ChunkHeader r;
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.uncompressed_size = in.u64("uncompressed_size");
  r.uncompressed_crc = in.u32("uncompressed_crc");
  r.compression = in.string("compression");
  r.records_size = in.u64("records");
  if (records_field_offset) *records_field_offset = in.position();
  return r;
}

MessageIndex parse_message_index(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "MessageIndex");
  MessageIndex r;
  r.channel_id = in.u16("channel_id");
  FieldReader array = in.sized("records");
  while (!array.at_end()) {
    const auto time = array.u64("records");
    r.entries.emplace_back(time, array.u64("records"));
  }
  return r;
}

ChunkIndex parse_chunk_index(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "ChunkIndex");
  ChunkIndex r;
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.chunk_start_offset = in.u64("chunk_start_offset");
  r.chunk_length = in.u64("chunk_length");
  r.message_index_offsets = in.u16_u64_map("message_index_offsets");
  r.message_index_length = in.u64("message_index_length");
  r.compression = in.string("compression");
  r.compressed_size = in.u64("compressed_size");
  r.uncompressed_size = in.u64("uncompressed_size");
  return r;
}

Statistics parse_statistics(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Statistics");
  Statistics r;
  r.message_count = in.u64("message_count");
  r.schema_count = in.u16("schema_count");
  r.channel_count = in.u32("channel_count");
  r.attachment_count = in.u32("attachment_count");
  r.metadata_count = in.u32("metadata_count");
  r.chunk_count = in.u32("chunk_count");
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.channel_message_counts = in.u16_u64_map("channel_message_counts");
  return r;
}

SummaryOffset parse_summary_offset(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "SummaryOffset");
  SummaryOffset r;
  r.group_opcode = in.u8("group_opcode");
  r.group_start = in.u64("group_start");
  r.group_length = in.u64("group_length");
  return r;
}

DataEnd parse_data_end(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "DataEnd");
  DataEnd r;
  r.data_section_crc = in.u32("data_section_crc");
  return r;
}

Footer parse_footer(const std::uint8_t* content, std::size_t size, const ParseContext& where)
{
  FieldReader in(content, size, where, "Footer");
  Footer r;
  r.summary_start = in.u64("summary_start");
  r.summary_offset_start = in.u64("summary_offset_start");
  r.summary_crc = in.u32("summary_crc");
  return r;
}

}  // namespace curvetrack::mcap
