#include "mcap/crc32.hpp"

#include <array>
#include <cstring>

namespace curvetrack::mcap {
namespace {

// Slicing-by-8 tables: table[k][b] is the CRC of byte b followed by k zero bytes, so eight input
// bytes are folded per step (several GB/s instead of ~0.5 GB/s byte-wise; chunks are checksummed
// on the recorder's write path).
using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

Tables make_tables()
{
  Tables t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    t[0][b] = c;
  }
  for (std::uint32_t b = 0; b < 256; ++b)
    for (int k = 1; k < 8; ++k) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  return t;
}

const Tables& tables()
{
  static const Tables t = make_tables();
  return t;
}

// Polynomials over GF(2) modulo the CRC polynomial, in the reflected bit order CRC-32 uses (x^k is
// bit 31-k): a * b mod P.
std::uint32_t multiply_mod_p(std::uint32_t a, std::uint32_t b)
{
  std::uint32_t product = 0;
  for (std::uint32_t bit = 1u << 31; bit != 0; bit >>= 1) {
    if (a & bit) product ^= b;
    b = (b & 1u) ? (b >> 1) ^ 0xEDB88320u : b >> 1;  // b *= x
  }
  return product;
}

// x^(8 n) mod P: appending n zero bytes multiplies the (unconditioned) CRC by this.
std::uint32_t x_pow_8n_mod_p(std::uint64_t n)
{
  std::uint32_t result = 1u << 31;  // x^0
  std::uint32_t square = 1u << 23;  // x^8
  for (; n != 0; n >>= 1) {
    if (n & 1u) result = multiply_mod_p(square, result);
    square = multiply_mod_p(square, square);
  }
  return result;
}

}  // namespace

std::uint32_t crc32_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t size_b)
{
  // The pre- and post-inversions cancel out this way (as in zlib's crc32_combine).
  return multiply_mod_p(x_pow_8n_mod_p(size_b), crc_a) ^ crc_b;
}

void Crc32::append(std::uint32_t crc, std::uint64_t size) { state_ = ~crc32_combine(value(), crc, size); }

void Crc32::update(const void* data, std::size_t size)
{
  const auto& t = tables();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = state_;
  while (size >= 8) {
    std::uint32_t lo;
    std::uint32_t hi;
    std::memcpy(&lo, p, 4);
    std::memcpy(&hi, p + 4, 4);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    lo = __builtin_bswap32(lo);
    hi = __builtin_bswap32(hi);
#endif
    lo ^= c;
    c = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
        t[3][hi & 0xFFu] ^ t[2][(hi >> 8) & 0xFFu] ^ t[1][(hi >> 16) & 0xFFu] ^ t[0][hi >> 24];
    p += 8;
    size -= 8;
  }
  while (size-- > 0) c = (c >> 8) ^ t[0][(c ^ *p++) & 0xFFu];
  state_ = c;
}

std::uint32_t crc32(const void* data, std::size_t size)
{
  Crc32 crc;
  crc.update(data, size);
  return crc.value();
}

}  // namespace curvetrack::mcap
