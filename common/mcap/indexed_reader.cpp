#include "mcap/indexed_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <queue>
#include <system_error>

#include "mcap/crc32.hpp"

namespace curvetrack::mcap {
namespace {

class File {
 public:
  explicit File(const std::string& path) : path_(path)
  {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot open MCAP file " + path);
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
      const int err = errno;
      ::close(fd_);
      throw std::system_error(err, std::generic_category(), "cannot stat MCAP file " + path);
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~File()
  {
    if (fd_ >= 0) ::close(fd_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  int release()
  {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  std::uint64_t size() const { return size_; }
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// Reads exactly n bytes at offset, or throws Truncated naming what was being read.
std::vector<std::uint8_t> read_at(int fd, const std::string& path, std::uint64_t file_size, std::uint64_t offset,
                                  std::uint64_t n, const std::string& what)
{
  if (offset > file_size || n > file_size - offset)
    throw FormatError(FormatError::Kind::Corrupt, offset, path,
                      what + " (" + std::to_string(n) + " bytes) lies past the end of the file (" +
                          std::to_string(file_size) + " bytes)");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n));
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t k = ::pread(fd, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (k < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "reading MCAP file " + path);
    }
    if (k == 0) throw FormatError(FormatError::Kind::Truncated, offset + done, path, "the file ends inside " + what);
    done += static_cast<std::size_t>(k);
  }
  return out;
}

std::string hex32(std::uint32_t v)
{
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

Summary read_summary_fd(int fd, const std::string& path, std::uint64_t size)
{
  using Kind = FormatError::Kind;
  const std::uint64_t min_size = 2 * kMagic.size() + kRecordPrefixSize + 8 + kFooterRecordSize;
  if (size < min_size)
    throw FormatError(Kind::Truncated, size, path, "the file is too short (" + std::to_string(size) + " bytes) to be a complete MCAP file");
  const auto head = read_at(fd, path, size, 0, kMagic.size() + kRecordPrefixSize, "the leading magic");
  if (!std::equal(kMagic.begin(), kMagic.end(), head.begin()))
    throw FormatError(Kind::Corrupt, 0, path, "bad leading magic: not an MCAP file (version 0)");
  const std::uint64_t tail_offset = size - kMagic.size() - kFooterRecordSize;
  const auto tail = read_at(fd, path, size, tail_offset, kFooterRecordSize + kMagic.size(), "the Footer");
  if (!std::equal(kMagic.begin(), kMagic.end(), tail.begin() + kFooterRecordSize))
    throw FormatError(Kind::Truncated, size - kMagic.size(), path,
                      "no closing magic: the file is cut or its writer did not close it");
  if (tail[0] != static_cast<std::uint8_t>(Opcode::Footer) || load_u64(&tail[1]) != kFooterContentSize)
    throw FormatError(Kind::Corrupt, tail_offset, path, "no Footer record before the closing magic");

  Summary s;
  s.file_size = size;
  s.footer = parse_footer(&tail[kRecordPrefixSize], kFooterContentSize, ParseContext{tail_offset + kRecordPrefixSize, &path});

  if (head[kMagic.size()] != static_cast<std::uint8_t>(Opcode::Header))
    throw FormatError(Kind::Corrupt, kMagic.size(), path, "the first record is not a Header");
  const std::uint64_t header_length = load_u64(&head[kMagic.size() + 1]);
  const auto header = read_at(fd, path, size, kMagic.size() + kRecordPrefixSize, header_length, "the Header record");
  s.header = parse_header(header.data(), header.size(), ParseContext{kMagic.size() + kRecordPrefixSize, &path});

  const Footer& f = s.footer;
  if (f.summary_start == 0)
    throw FormatError(Kind::Unsupported, tail_offset, path, "the file has no summary section (not indexed): read it as a stream");
  if (f.summary_start > tail_offset || (f.summary_offset_start != 0 && (f.summary_offset_start < f.summary_start ||
                                                                         f.summary_offset_start > tail_offset)))
    throw FormatError(Kind::Corrupt, tail_offset, path, "Footer offsets point outside the summary");
  const auto summary = read_at(fd, path, size, f.summary_start, tail_offset - f.summary_start, "the summary section");
  if (f.summary_crc != 0) {
    Crc32 crc;
    crc.update(summary.data(), summary.size());
    crc.update(tail.data(), kRecordPrefixSize + 16);
    if (crc.value() != f.summary_crc)
      throw FormatError(Kind::Corrupt, f.summary_start, path,
                        "summary CRC mismatch: the summary hashes to " + hex32(crc.value()) + ", the Footer says " +
                            hex32(f.summary_crc));
  }

  for (std::size_t pos = 0; pos < summary.size();) {
    const std::uint64_t record_offset = f.summary_start + pos;
    if (summary.size() - pos < kRecordPrefixSize || load_u64(&summary[pos + 1]) > summary.size() - pos - kRecordPrefixSize)
      throw FormatError(Kind::Corrupt, record_offset, path, "a summary record runs past the summary section");
    const std::uint8_t opcode = summary[pos];
    const auto length = static_cast<std::size_t>(load_u64(&summary[pos + 1]));
    const std::uint8_t* c = &summary[pos + kRecordPrefixSize];
    const ParseContext where{record_offset + kRecordPrefixSize, &path};
    switch (static_cast<Opcode>(opcode)) {
      case Opcode::Schema: {
        Schema schema = parse_schema(c, length, where);
        if (schema.id != 0) s.schemas[schema.id] = std::move(schema);
        break;
      }
      case Opcode::Channel: {
        Channel channel = parse_channel(c, length, where);
        s.channels[channel.id] = std::move(channel);
        break;
      }
      case Opcode::Statistics: s.statistics = parse_statistics(c, length, where); break;
      case Opcode::ChunkIndex: s.chunk_indexes.push_back(parse_chunk_index(c, length, where)); break;
      case Opcode::SummaryOffset: s.summary_offsets.push_back(parse_summary_offset(c, length, where)); break;
      default: break;  // attachment and metadata indexes, future records
    }
    pos += kRecordPrefixSize + length;
  }
  return s;
}

}  // namespace

Summary read_summary(const std::string& path)
{
  File file(path);
  return read_summary_fd(file.fd(), path, file.size());
}

IndexedReader::IndexedReader(const std::string& path) : path_(path)
{
  File file(path);
  summary_ = read_summary_fd(file.fd(), path, file.size());
  fd_ = file.release();
}

IndexedReader::~IndexedReader()
{
  if (fd_ >= 0) ::close(fd_);
}

void IndexedReader::for_each_message(const std::function<void(const Message&, const Channel&)>& visit,
                                     const std::set<std::string>& topics) const
{
  using Kind = FormatError::Kind;
  std::set<std::uint16_t> wanted;
  for (const auto& [id, channel] : summary_.channels)
    if (topics.empty() || topics.count(channel.topic)) wanted.insert(id);

  // Chunks in order of their first message; messages from chunks overlapping in time are merged.
  std::vector<const ChunkIndex*> chunks;
  for (const auto& ci : summary_.chunk_indexes) {
    bool relevant = ci.message_index_offsets.empty();  // no per-channel index: must look inside
    for (const auto& [channel, offset] : ci.message_index_offsets) relevant = relevant || wanted.count(channel) > 0;
    if (relevant) chunks.push_back(&ci);
  }
  std::stable_sort(chunks.begin(), chunks.end(),
                   [](const ChunkIndex* a, const ChunkIndex* b) { return a->message_start_time < b->message_start_time; });

  struct Pending {
    std::uint64_t log_time;
    std::uint64_t order;  // file order among loaded messages
    std::size_t slot;
  };
  auto later = [](const Pending& a, const Pending& b) {
    return a.log_time != b.log_time ? a.log_time > b.log_time : a.order > b.order;
  };
  std::priority_queue<Pending, std::vector<Pending>, decltype(later)> heap(later);
  std::vector<Message> slots;
  std::vector<std::size_t> free_slots;
  std::uint64_t order = 0;

  auto load = [&](const ChunkIndex& ci) {
    const auto record = read_at(fd_, path_, summary_.file_size, ci.chunk_start_offset, ci.chunk_length, "a Chunk record");
    if (record.size() < kRecordPrefixSize || record[0] != static_cast<std::uint8_t>(Opcode::Chunk) ||
        load_u64(&record[1]) != record.size() - kRecordPrefixSize)
      throw FormatError(Kind::Corrupt, ci.chunk_start_offset, path_, "the chunk index does not point at a Chunk record");
    std::size_t records_field = 0;
    const ChunkHeader h = parse_chunk_header(&record[kRecordPrefixSize], record.size() - kRecordPrefixSize,
                                             ParseContext{ci.chunk_start_offset + kRecordPrefixSize, &path_}, &records_field);
    if (!h.compression.empty())
      throw FormatError(Kind::Unsupported, ci.chunk_start_offset, path_,
                        "chunk compressed with '" + h.compression + "': this reader reads uncompressed chunks only");
    const std::size_t begin = kRecordPrefixSize + records_field;
    if (h.records_size != record.size() - begin)
      throw FormatError(Kind::Corrupt, ci.chunk_start_offset, path_, "Chunk records field does not fill the record");
    if (h.uncompressed_crc != 0) {
      const std::uint32_t crc = crc32(&record[begin], record.size() - begin);
      if (crc != h.uncompressed_crc)
        throw FormatError(Kind::Corrupt, ci.chunk_start_offset, path_,
                          "Chunk CRC mismatch: its records hash to " + hex32(crc) + ", the chunk says " +
                              hex32(h.uncompressed_crc));
    }
    for (std::size_t pos = begin; pos < record.size();) {
      const std::uint64_t offset = ci.chunk_start_offset + pos;
      if (record.size() - pos < kRecordPrefixSize || load_u64(&record[pos + 1]) > record.size() - pos - kRecordPrefixSize)
        throw FormatError(Kind::Corrupt, offset, path_, "a record inside the chunk runs past the chunk's end");
      const auto length = static_cast<std::size_t>(load_u64(&record[pos + 1]));
      if (record[pos] == static_cast<std::uint8_t>(Opcode::Message)) {
        Message m = parse_message(&record[pos + kRecordPrefixSize], length, ParseContext{offset + kRecordPrefixSize, &path_});
        if (wanted.count(m.channel_id)) {
          std::size_t slot;
          if (free_slots.empty()) {
            slot = slots.size();
            slots.push_back(std::move(m));
          } else {
            slot = free_slots.back();
            free_slots.pop_back();
            slots[slot] = std::move(m);
          }
          heap.push({slots[slot].log_time, order++, slot});
        } else if (summary_.channels.count(m.channel_id) == 0) {
          throw FormatError(Kind::Corrupt, offset, path_,
                            "Message on channel " + std::to_string(m.channel_id) + ", which the summary does not list");
        }
      }
      pos += kRecordPrefixSize + length;
    }
  };

  std::size_t next_chunk = 0;
  for (;;) {
    while (next_chunk < chunks.size() && (heap.empty() || chunks[next_chunk]->message_start_time <= heap.top().log_time))
      load(*chunks[next_chunk++]);
    if (heap.empty()) break;
    const Pending top = heap.top();
    heap.pop();
    const Message& m = slots[top.slot];
    visit(m, summary_.channels.at(m.channel_id));
    free_slots.push_back(top.slot);
  }
}

}  // namespace curvetrack::mcap
