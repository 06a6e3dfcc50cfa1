// CRC-32 (ISO-HDLC / zlib / PNG polynomial, reflected 0xEDB88320): the checksum MCAP uses for
// chunk records, the data section and the summary section.
#pragma once

#include <cstddef>
#include <cstdint>

namespace curvetrack::mcap {

// Incremental CRC-32: feed bytes in any number of pieces, read value() at any time.
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  // As if update() were called with `size` bytes whose own CRC-32 is `crc` (O(log size) work):
  // lets the writer fold a chunk, already hashed for its chunk CRC, into the data-section CRC.
  void append(std::uint32_t crc, std::uint64_t size);
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

// One-shot CRC-32 of a buffer ("123456789" -> 0xCBF43926).
std::uint32_t crc32(const void* data, std::size_t size);

// The CRC-32 of A followed by B, from crc32(A), crc32(B) and the length of B.
std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t size_b);

}  // namespace curvetrack::mcap
