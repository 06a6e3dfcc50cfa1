// Recovery of a recording whose writer was killed (SIGKILL, power loss, full disk): such a file has
// no summary and may end inside a chunk. recover() rewrites everything readable into a complete,
// indexed file.
#pragma once

#include <cstdint>
#include <string>

#include "mcap/writer.hpp"

namespace curvetrack::mcap {

struct RecoveryReport {
  std::uint64_t input_size = 0;
  bool input_complete = false;   // the input was a complete file already (read to its closing magic)
  std::uint64_t cut_offset = 0;  // where the input stopped being readable (== input_size when complete)
  std::string problem;           // why reading stopped there ("" when complete)
  std::uint64_t messages_recovered = 0;
  std::uint64_t messages_from_cut_chunk = 0;  // of those, from the chunk the cut went through
  std::uint64_t chunks_recovered = 0;         // complete, CRC-checked chunks read from the input
  std::uint64_t schemas = 0;
  std::uint64_t channels = 0;

  // One line for a user, e.g. "recovered 1200 messages on 5 channels (9 complete chunks, 14 messages
  // from the cut chunk); input readable up to byte 81234 of 90000: <why>".
  std::string describe() const;
};

// Reads input with a StreamReader up to its first problem and writes every message that was
// completely written there (with all schemas and channels, ids renumbered in order of appearance)
// to output, which gets a summary and index. Messages of a chunk cut by the end of the file are
// kept if their whole record is present: a killed writer leaves a prefix of a chunk, not damage
// (their chunk CRC cannot be checked). A chunk with a bad CRC or a malformed record ends the
// recovery before it. Throws FormatError if input has no readable MCAP Header or uses an
// unsupported feature (a compressed chunk), std::invalid_argument if output is input, and
// std::system_error on I/O errors.
RecoveryReport recover(const std::string& input, const std::string& output, const WriterOptions& options = {});

}  // namespace curvetrack::mcap
