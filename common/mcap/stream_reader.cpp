#include "mcap/stream_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "mcap/crc32.hpp"

namespace curvetrack::mcap {
namespace {

std::string hex32(std::uint32_t v)
{
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

// Where the bytes come from: a file or memory. read() returns fewer bytes only at the end.
class Source {
 public:
  virtual ~Source() = default;
  virtual std::size_t read(std::uint8_t* dst, std::size_t n) = 0;
  virtual std::uint64_t size() const = 0;
};

class FileSource : public Source {
 public:
  explicit FileSource(const std::string& path)
  {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw std::system_error(errno, std::generic_category(), "cannot open MCAP file " + path);
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
    if (std::fseek(file_, 0, SEEK_END) == 0) {
      const long end = std::ftell(file_);
      size_ = end > 0 ? static_cast<std::uint64_t>(end) : 0;
    }
    std::fseek(file_, 0, SEEK_SET);
  }
  ~FileSource() override { std::fclose(file_); }
  std::size_t read(std::uint8_t* dst, std::size_t n) override { return std::fread(dst, 1, n, file_); }
  std::uint64_t size() const override { return size_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
};

class MemorySource : public Source {
 public:
  explicit MemorySource(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}
  std::size_t read(std::uint8_t* dst, std::size_t n) override
  {
    const std::size_t k = std::min(n, bytes_.size() - pos_);
    if (k == 0) return 0;  // an empty buffer's data() may be null, and memcpy from null is undefined
    std::memcpy(dst, bytes_.data() + pos_, k);
    pos_ += k;
    return k;
  }
  std::uint64_t size() const override { return bytes_.size(); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

struct StreamReader::Impl {
  enum class State { Start, Data, Summary, Done };

  std::unique_ptr<Source> source;
  std::string name;
  ReaderOptions options;
  State state = State::Start;
  std::uint64_t pos = 0;  // bytes consumed from the source
  std::optional<FormatError> error;  // once set, every next() throws it

  Header header;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t salvaged = 0;
  std::uint64_t message_offset = 0;

  Crc32 data_crc;
  Crc32 summary_crc;
  std::uint64_t summary_start = 0;
  bool data_end = false;
  std::optional<Footer> footer;
  std::optional<Statistics> statistics;
  std::vector<ChunkIndex> chunk_indexes;

  std::vector<std::uint8_t> content;  // the current top-level record's content
  // The chunk being handed out: its records are content[chunk_begin, chunk_end).
  bool in_chunk = false;
  bool chunk_salvaged = false;
  std::size_t chunk_begin = 0;
  std::size_t chunk_pos = 0;
  std::size_t chunk_end = 0;
  std::uint64_t chunk_file_offset = 0;  // file offset of content[chunk_begin]
  std::optional<FormatError> after_chunk_error;  // thrown once a salvaged chunk is handed out

  [[noreturn]] void fail(FormatError::Kind kind, std::uint64_t offset, const std::string& what)
  {
    error = FormatError(kind, offset, name, what);
    throw *error;
  }

  ParseContext at(std::uint64_t content_offset) const { return ParseContext{content_offset, &name}; }

  std::uint64_t remaining() const { return source->size() > pos ? source->size() - pos : 0; }

  std::size_t read_some(std::uint8_t* dst, std::size_t n)
  {
    const std::size_t k = source->read(dst, n);
    pos += k;
    return k;
  }

  void read_magic(const char* where)
  {
    std::uint8_t magic[8];
    const std::uint64_t start = pos;
    const std::size_t got = read_some(magic, sizeof magic);
    if (got < sizeof magic)
      fail(FormatError::Kind::Truncated, start,
           std::string("the file ends inside the ") + where + " magic (at byte " + std::to_string(start + got) + ")");
    if (std::memcmp(magic, kMagic.data(), kMagic.size()) != 0)
      fail(FormatError::Kind::Corrupt, start, std::string("bad ") + where + " magic: not an MCAP file (version 0)");
    if (state == State::Start) data_crc.update(magic, sizeof magic);  // the data-section CRC starts at byte 0
  }

  void add_schema(Schema schema, std::uint64_t record_offset)
  {
    if (schema.id == 0) return;  // the spec says to ignore these
    auto [it, inserted] = schemas.emplace(schema.id, schema);
    if (!inserted && !(it->second == schema))
      fail(FormatError::Kind::Corrupt, record_offset,
           "Schema " + std::to_string(schema.id) + " differs from an earlier Schema record with the same id");
  }

  void add_channel(Channel channel, std::uint64_t record_offset)
  {
    if (channel.schema_id != 0 && schemas.count(channel.schema_id) == 0)
      fail(FormatError::Kind::Corrupt, record_offset,
           "Channel " + std::to_string(channel.id) + " ('" + channel.topic + "') refers to schema " +
               std::to_string(channel.schema_id) + ", which has not appeared before it");
    auto [it, inserted] = channels.emplace(channel.id, channel);
    if (!inserted && !(it->second == channel))
      fail(FormatError::Kind::Corrupt, record_offset,
           "Channel " + std::to_string(channel.id) + " differs from an earlier Channel record with the same id");
  }

  void take_message(const std::uint8_t* p, std::size_t n, std::uint64_t record_offset, Message& out)
  {
    out = parse_message(p, n, at(record_offset + kRecordPrefixSize));
    if (channels.count(out.channel_id) == 0)
      fail(FormatError::Kind::Corrupt, record_offset,
           "Message on channel " + std::to_string(out.channel_id) + ", which has not appeared before it");
    message_offset = record_offset;
    ++messages;
  }

  // Summary-only records in the data section mean the DataEnd record is missing or damaged.
  void require_summary(const std::string& what, std::uint64_t record_offset)
  {
    if (state != State::Summary)
      fail(FormatError::Kind::Corrupt, record_offset, "a " + what + " record in the data section (before DataEnd)");
  }

  // Next record inside the current chunk; true if it was a message.
  bool next_in_chunk(Message& out)
  {
    const std::uint64_t record_offset = chunk_file_offset + (chunk_pos - chunk_begin);
    const std::size_t left = chunk_end - chunk_pos;
    if (left < kRecordPrefixSize || load_u64(&content[chunk_pos + 1]) > left - kRecordPrefixSize) {
      if (chunk_salvaged) {  // the cut: the rest of this record was never written
        chunk_pos = chunk_end;
        return false;
      }
      fail(FormatError::Kind::Corrupt, record_offset, "a record inside the chunk runs past the chunk's end");
    }
    const std::uint8_t opcode = content[chunk_pos];
    const auto length = static_cast<std::size_t>(load_u64(&content[chunk_pos + 1]));
    const std::uint8_t* body = &content[chunk_pos + kRecordPrefixSize];
    chunk_pos += kRecordPrefixSize + length;
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::Schema: add_schema(parse_schema(body, length, at(record_offset + kRecordPrefixSize)), record_offset); return false;
      case Opcode::Channel: add_channel(parse_channel(body, length, at(record_offset + kRecordPrefixSize)), record_offset); return false;
      case Opcode::Message:
        take_message(body, length, record_offset, out);
        if (chunk_salvaged) ++salvaged;
        return true;
      default:
        if (opcode == 0) fail(FormatError::Kind::Corrupt, record_offset, "invalid opcode 0x00 inside a chunk");
        return false;  // not allowed in chunks by the spec, but harmless to skip
    }
  }

  void start_chunk(std::uint64_t record_offset, std::size_t available, bool truncated)
  {
    std::size_t records_field = 0;
    const ChunkHeader h = parse_chunk_header(content.data(), available, at(record_offset + kRecordPrefixSize), &records_field);
    if (!h.compression.empty())
      fail(FormatError::Kind::Unsupported, record_offset,
           "chunk compressed with '" + h.compression + "': this reader reads uncompressed chunks only");
    const std::size_t present = available - records_field;
    if (!truncated) {
      if (h.records_size != present)
        fail(FormatError::Kind::Corrupt, record_offset,
             "Chunk records field is " + std::to_string(h.records_size) + " bytes, the record has room for " +
                 std::to_string(present));
      if (h.uncompressed_size != h.records_size)
        fail(FormatError::Kind::Corrupt, record_offset, "uncompressed Chunk whose uncompressed_size differs from its records size");
      if (options.validate_crcs && h.uncompressed_crc != 0) {
        const std::uint32_t crc = crc32(content.data() + records_field, present);
        if (crc != h.uncompressed_crc)
          fail(FormatError::Kind::Corrupt, record_offset,
               "Chunk CRC mismatch: its records hash to " + hex32(crc) + ", the chunk says " + hex32(h.uncompressed_crc));
      }
      ++chunks;
    }
    in_chunk = true;
    chunk_salvaged = truncated;
    chunk_begin = records_field;
    chunk_pos = records_field;
    chunk_end = records_field + static_cast<std::size_t>(std::min<std::uint64_t>(h.records_size, present));
    chunk_file_offset = record_offset + kRecordPrefixSize + records_field;
  }

  // Reads one top-level record; true if it was a Message (returned in out).
  bool next_record(Message& out)
  {
    const std::uint64_t record_offset = pos;
    std::uint8_t prefix[kRecordPrefixSize];
    const std::size_t got = read_some(prefix, sizeof prefix);
    if (got == 0) {
      fail(FormatError::Kind::Truncated, record_offset,
           state == State::Data
               ? "the file ends without DataEnd, summary and Footer: its writer did not close it (killed?)"
               : "the file ends in the summary section, before the Footer");
    }
    if (got < sizeof prefix)
      fail(FormatError::Kind::Truncated, record_offset, "the file ends inside a record's opcode and length");
    const std::uint8_t opcode = prefix[0];
    const std::uint64_t length = load_u64(prefix + 1);
    const std::string what = opcode_name(opcode);
    if (opcode == 0) fail(FormatError::Kind::Corrupt, record_offset, "invalid opcode 0x00");
    if (state == State::Start && opcode != static_cast<std::uint8_t>(Opcode::Header))
      fail(FormatError::Kind::Corrupt, record_offset, "the first record is " + what + ", not Header");

    if (length > remaining()) {
      const std::string cut = what + " record declares " + std::to_string(length) + " content bytes but the file ends " +
                              std::to_string(remaining()) + " bytes later (at byte " + std::to_string(source->size()) + ")";
      if (options.salvage_truncated_chunk && opcode == static_cast<std::uint8_t>(Opcode::Chunk) && state == State::Data) {
        content.resize(static_cast<std::size_t>(remaining()));
        read_some(content.data(), content.size());
        const FormatError truncation(FormatError::Kind::Truncated, record_offset, name, cut);
        try {
          start_chunk(record_offset, content.size(), /*truncated=*/true);
        } catch (const FormatError&) {
          error = truncation;  // too little of the chunk to salvage anything
          throw *error;
        }
        after_chunk_error = truncation;
        return false;
      }
      fail(FormatError::Kind::Truncated, record_offset, cut);
    }
    content.resize(static_cast<std::size_t>(length));
    if (read_some(content.data(), content.size()) < content.size())
      fail(FormatError::Kind::Truncated, record_offset, "the file ends inside the " + what + " record");

    const bool is_footer = opcode == static_cast<std::uint8_t>(Opcode::Footer);
    const bool is_data_end = opcode == static_cast<std::uint8_t>(Opcode::DataEnd);
    if ((state == State::Start || state == State::Data) && !is_data_end) {
      data_crc.update(prefix, sizeof prefix);
      data_crc.update(content.data(), content.size());
    } else if (state == State::Summary && !is_footer) {
      summary_crc.update(prefix, sizeof prefix);
      summary_crc.update(content.data(), content.size());
    }

    const ParseContext where = at(record_offset + kRecordPrefixSize);
    const std::uint8_t* c = content.data();
    const std::size_t n = content.size();
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::Header:
        if (state != State::Start) fail(FormatError::Kind::Corrupt, record_offset, "a second Header record");
        header = parse_header(c, n, where);
        state = State::Data;
        return false;
      case Opcode::Schema: add_schema(parse_schema(c, n, where), record_offset); return false;
      case Opcode::Channel: add_channel(parse_channel(c, n, where), record_offset); return false;
      case Opcode::Message:
        if (state != State::Data) fail(FormatError::Kind::Corrupt, record_offset, "a Message record after DataEnd");
        take_message(c, n, record_offset, out);
        return true;
      case Opcode::Chunk:
        if (state != State::Data) fail(FormatError::Kind::Corrupt, record_offset, "a Chunk record after DataEnd");
        start_chunk(record_offset, n, /*truncated=*/false);
        return false;
      case Opcode::DataEnd: {
        if (state != State::Data) fail(FormatError::Kind::Corrupt, record_offset, "a second DataEnd record");
        const DataEnd d = parse_data_end(c, n, where);
        if (options.validate_crcs && d.data_section_crc != 0 && d.data_section_crc != data_crc.value())
          fail(FormatError::Kind::Corrupt, record_offset,
               "data section CRC mismatch: bytes 0.." + std::to_string(record_offset) + " hash to " +
                   hex32(data_crc.value()) + ", DataEnd says " + hex32(d.data_section_crc));
        data_end = true;
        state = State::Summary;
        summary_start = pos;
        return false;
      }
      case Opcode::Statistics:
        require_summary(what, record_offset);
        statistics = parse_statistics(c, n, where);
        return false;
      case Opcode::ChunkIndex:
        require_summary(what, record_offset);
        chunk_indexes.push_back(parse_chunk_index(c, n, where));
        return false;
      case Opcode::SummaryOffset:
      case Opcode::AttachmentIndex:
      case Opcode::MetadataIndex:
        require_summary(what, record_offset);
        return false;
      case Opcode::Footer: {
        const Footer f = parse_footer(c, n, where);
        if (!data_end && f.summary_start != 0)
          fail(FormatError::Kind::Corrupt, record_offset, "the Footer points at a summary section but there is no DataEnd record");
        if (data_end && f.summary_start != 0 && f.summary_start != summary_start)
          fail(FormatError::Kind::Corrupt, record_offset,
               "Footer summary_start is " + std::to_string(f.summary_start) + " but the summary starts at byte " +
                   std::to_string(summary_start));
        if (options.validate_crcs && data_end && f.summary_start != 0 && f.summary_crc != 0) {
          summary_crc.update(prefix, sizeof prefix);
          summary_crc.update(c, 16);  // summary_start, summary_offset_start
          if (summary_crc.value() != f.summary_crc)
            fail(FormatError::Kind::Corrupt, record_offset,
                 "summary CRC mismatch: bytes " + std::to_string(summary_start) + ".." +
                     std::to_string(record_offset + kRecordPrefixSize + 16) + " hash to " + hex32(summary_crc.value()) +
                     ", the Footer says " + hex32(f.summary_crc));
        }
        footer = f;
        read_magic("closing");
        if (remaining() > 0)
          fail(FormatError::Kind::Corrupt, pos, std::to_string(remaining()) + " unexpected bytes after the closing magic");
        state = State::Done;
        return false;
      }
      default:
        // MessageIndex, Attachment, Metadata and their indexes, SummaryOffset, and opcodes from
        // later spec versions or extensions: nothing a streaming message reader needs.
        return false;
    }
  }

  bool next(Message& out)
  {
    if (error) throw *error;
    for (;;) {
      if (in_chunk) {
        if (chunk_pos < chunk_end) {
          if (next_in_chunk(out)) return true;
          continue;
        }
        in_chunk = false;
        if (after_chunk_error) {
          error = after_chunk_error;
          throw *error;
        }
      }
      if (state == State::Done) return false;
      if (state == State::Start && pos == 0) read_magic("leading");
      if (next_record(out)) return true;
    }
  }
};

StreamReader::StreamReader(const std::string& path, ReaderOptions options) : impl_(std::make_unique<Impl>())
{
  impl_->source = std::make_unique<FileSource>(path);
  impl_->name = path;
  impl_->options = options;
}

StreamReader::StreamReader(std::vector<std::uint8_t> bytes, std::string name, ReaderOptions options)
    : impl_(std::make_unique<Impl>())
{
  impl_->source = std::make_unique<MemorySource>(std::move(bytes));
  impl_->name = std::move(name);
  impl_->options = options;
}

StreamReader::~StreamReader() = default;
StreamReader::StreamReader(StreamReader&&) noexcept = default;
StreamReader& StreamReader::operator=(StreamReader&&) noexcept = default;

bool StreamReader::next(Message& message) { return impl_->next(message); }
std::uint64_t StreamReader::message_offset() const { return impl_->message_offset; }
std::uint64_t StreamReader::offset() const { return impl_->pos; }
std::uint64_t StreamReader::file_size() const { return impl_->source->size(); }
const std::string& StreamReader::name() const { return impl_->name; }
bool StreamReader::has_header() const { return impl_->state != Impl::State::Start; }
const Header& StreamReader::header() const { return impl_->header; }
const std::map<std::uint16_t, Schema>& StreamReader::schemas() const { return impl_->schemas; }
const std::map<std::uint16_t, Channel>& StreamReader::channels() const { return impl_->channels; }
const Channel& StreamReader::channel(std::uint16_t id) const { return impl_->channels.at(id); }
std::uint64_t StreamReader::message_count() const { return impl_->messages; }
std::uint64_t StreamReader::chunk_count() const { return impl_->chunks; }
std::uint64_t StreamReader::salvaged_message_count() const { return impl_->salvaged; }
bool StreamReader::has_data_end() const { return impl_->data_end; }
const std::optional<Footer>& StreamReader::footer() const { return impl_->footer; }
const std::optional<Statistics>& StreamReader::statistics() const { return impl_->statistics; }
const std::vector<ChunkIndex>& StreamReader::chunk_indexes() const { return impl_->chunk_indexes; }

std::uint64_t verify(const std::string& path)
{
  StreamReader reader(path);
  Message message;
  while (reader.next(message)) {
  }
  return reader.message_count();
}

}  // namespace curvetrack::mcap
