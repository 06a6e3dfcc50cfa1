#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mcap/crc32.hpp"

using curvetrack::mcap::Crc32;
using curvetrack::mcap::crc32;

TEST(Crc32, MatchesTheStandardCheckValue)
{
  const std::string check = "123456789";
  EXPECT_EQ(crc32(check.data(), check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(fox.data(), fox.size()), 0x414FA339u);
}

TEST(Crc32, IncrementalEqualsOneShotForEverySplit)
{
  std::vector<unsigned char> data(100);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned char>(i * 37 + 11);
  const auto whole = crc32(data.data(), data.size());
  for (std::size_t split = 0; split <= data.size(); ++split) {
    Crc32 crc;
    crc.update(data.data(), split);
    crc.update(data.data() + split, data.size() - split);
    EXPECT_EQ(crc.value(), whole) << "split at " << split;
  }
}

TEST(Crc32, CombineEqualsTheCrcOfTheConcatenation)
{
  std::vector<unsigned char> data(3000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned char>((i * 7919) >> 3);
  const auto whole = crc32(data.data(), data.size());
  for (std::size_t split : {0u, 1u, 7u, 8u, 9u, 1000u, 2999u, 3000u}) {
    const auto a = crc32(data.data(), split);
    const auto b = crc32(data.data() + split, data.size() - split);
    EXPECT_EQ(curvetrack::mcap::crc32_combine(a, b, data.size() - split), whole) << "split " << split;
    Crc32 crc;
    crc.update(data.data(), split);
    crc.append(b, data.size() - split);
    EXPECT_EQ(crc.value(), whole) << "split " << split;
  }
}
