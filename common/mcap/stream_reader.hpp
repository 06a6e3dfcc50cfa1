// A streaming MCAP reader: reads a file front to back, record by record, and hands out its
// messages in file order. It checks what a streaming reader can: the magic, record framing, each
// chunk's CRC (before any of its messages is returned), the data-section CRC at DataEnd, the
// summary CRC at the Footer and the closing magic.
//
// A truncated or corrupt file stops it with a FormatError naming the byte offset; every message
// returned before that came from a complete, CRC-checked record (the data-section CRC, which covers
// the whole data section, can only be checked at its end). Reads uncompressed chunks only (what
// curvetrack writes); a compressed chunk is FormatError::Kind::Unsupported.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mcap/format_error.hpp"
#include "mcap/records.hpp"

namespace curvetrack::mcap {

struct ReaderOptions {
  bool validate_crcs = true;
  // When the file ends inside a Chunk record (a writer killed while writing it), first return the
  // complete Message records present in the cut chunk, then throw the truncation error. Their CRC
  // cannot be checked: recover() uses this; a plain reader should not.
  bool salvage_truncated_chunk = false;
};

class StreamReader {
 public:
  // Opens path; throws std::system_error if it cannot be opened.
  explicit StreamReader(const std::string& path, ReaderOptions options = {});
  // Reads an in-memory file; name is used in error messages.
  StreamReader(std::vector<std::uint8_t> bytes, std::string name, ReaderOptions options = {});
  ~StreamReader();
  StreamReader(StreamReader&&) noexcept;
  StreamReader& operator=(StreamReader&&) noexcept;

  // Reads up to and returns the next message. Returns false at the end of a complete file (after
  // the Footer and the closing magic). Throws FormatError on a truncated or corrupt file, and again
  // on every later call.
  bool next(Message& message);

  // File offset of the Message record last returned (chunks are uncompressed, so this is where the
  // record's bytes are in the file).
  std::uint64_t message_offset() const;
  // Bytes consumed so far: every top-level record before this offset was complete and valid.
  std::uint64_t offset() const;
  std::uint64_t file_size() const;
  const std::string& name() const;

  // What has been read so far. The header is known after the first next().
  bool has_header() const;
  const Header& header() const;
  const std::map<std::uint16_t, Schema>& schemas() const;
  const std::map<std::uint16_t, Channel>& channels() const;
  const Channel& channel(std::uint16_t id) const;  // throws std::out_of_range
  std::uint64_t message_count() const;
  std::uint64_t chunk_count() const;
  // Messages returned from a cut chunk (ReaderOptions::salvage_truncated_chunk).
  std::uint64_t salvaged_message_count() const;

  // The summary as read at the end of the file (after next() returned false).
  bool has_data_end() const;
  const std::optional<Footer>& footer() const;
  const std::optional<Statistics>& statistics() const;
  const std::vector<ChunkIndex>& chunk_indexes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads a whole file with a StreamReader (every check, every message); throws FormatError on the
// first problem. Returns the number of messages.
std::uint64_t verify(const std::string& path);

}  // namespace curvetrack::mcap
