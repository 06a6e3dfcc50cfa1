// Truncated and corrupt files: never a crash, always a clear FormatError naming the byte offset;
// recover() keeps exactly the messages that were completely written.
#include <gtest/gtest.h>

#include "mcap/indexed_reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/stream_reader.hpp"
#include "mcap_test_util.hpp"

namespace curvetrack::mcap {
namespace {

using test::TempDir;

struct Sample {
  std::vector<std::uint8_t> bytes;
  std::vector<Message> messages;
  std::vector<std::uint64_t> message_ends;  // file offset just past each Message record
  Summary summary;
};

Sample make_sample(const TempDir& dir, int messages = 24)
{
  WriterOptions options;
  options.chunk_size = 300;  // a few messages per chunk
  Sample s;
  const auto path = dir.file("sample.mcap");
  s.messages = test::write_sample(path, messages, options, 20).messages;
  s.bytes = test::read_bytes(path);
  s.summary = read_summary(path);
  StreamReader reader(path);
  Message m;
  while (reader.next(m)) s.message_ends.push_back(reader.message_offset() + kRecordPrefixSize + 22 + m.data.size());
  return s;
}

// Reads all of bytes; returns the messages read and the error (if any).
std::vector<Message> read_all(const std::vector<std::uint8_t>& bytes, std::optional<FormatError>* error)
{
  StreamReader reader(bytes, "damaged.mcap");
  std::vector<Message> out;
  Message m;
  try {
    while (reader.next(m)) out.push_back(m);
  } catch (const FormatError& e) {
    *error = e;
  }
  return out;
}

TEST(McapDamaged, TruncationAtEveryOffsetGivesAnErrorNamingTheOffset)
{
  TempDir dir("truncate");
  const Sample s = make_sample(dir);
  ASSERT_GT(s.summary.chunk_indexes.size(), 3u);
  for (std::size_t cut = 0; cut < s.bytes.size(); ++cut) {
    const std::vector<std::uint8_t> part(s.bytes.begin(), s.bytes.begin() + static_cast<long>(cut));
    std::optional<FormatError> error;
    const auto got = read_all(part, &error);
    ASSERT_TRUE(error.has_value()) << "a file cut at byte " << cut << " read as complete";
    EXPECT_EQ(error->kind(), FormatError::Kind::Truncated) << "cut " << cut << ": " << error->what();
    EXPECT_LE(error->offset(), cut) << error->what();
    EXPECT_NE(std::string(error->what()).find("byte offset " + std::to_string(error->offset())), std::string::npos);
    // Whatever was returned is a prefix of what was written.
    ASSERT_LE(got.size(), s.messages.size());
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i].data, s.messages[i].data) << "cut " << cut;
  }
  std::optional<FormatError> error;
  EXPECT_EQ(read_all(s.bytes, &error).size(), s.messages.size());
  EXPECT_FALSE(error.has_value());
}

TEST(McapDamaged, EveryFlippedByteIsDetected)
{
  TempDir dir("flip");
  const Sample s = make_sample(dir, 12);
  for (std::size_t i = 0; i < s.bytes.size(); ++i) {
    auto bad = s.bytes;
    bad[i] ^= 0x5A;
    std::optional<FormatError> error;
    read_all(bad, &error);
    ASSERT_TRUE(error.has_value()) << "flipping byte " << i << " went unnoticed";
    EXPECT_LE(error->offset(), bad.size());
  }
}

TEST(McapDamaged, IndexedReaderNeverCrashesOnAFlippedByte)
{
  TempDir dir("flip_indexed");
  const Sample s = make_sample(dir, 12);
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < s.bytes.size(); ++i) {
    auto bad = s.bytes;
    bad[i] ^= 0xA5;
    const auto path = dir.file("bad.mcap");
    test::write_bytes(path, bad.data(), bad.size());
    try {
      IndexedReader reader(path);
      std::size_t n = 0;
      reader.for_each_message([&](const Message&, const Channel&) { ++n; });
      // Accepted: then the damage was outside what an indexed read looks at (e.g. a MessageIndex
      // or a chunk's time fields), and every message is still there.
      EXPECT_EQ(n, s.messages.size()) << "byte " << i;
    } catch (const FormatError& e) {
      ++rejected;
      EXPECT_LE(e.offset(), bad.size());
    }
  }
  EXPECT_GT(rejected, s.bytes.size() / 2);
}

TEST(McapDamaged, ChunkCorruptionNamesTheChunkOffsetBeforeReturningItsMessages)
{
  TempDir dir("chunk_crc");
  const Sample s = make_sample(dir);
  const ChunkIndex& second = s.summary.chunk_indexes.at(1);
  auto bad = s.bytes;
  bad[second.chunk_start_offset + second.chunk_length - 3] ^= 0x01;  // inside its last message
  std::optional<FormatError> error;
  const auto got = read_all(bad, &error);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), FormatError::Kind::Corrupt);
  EXPECT_EQ(error->offset(), second.chunk_start_offset);
  EXPECT_NE(std::string(error->what()).find("CRC"), std::string::npos) << error->what();
  // Only the first chunk's messages came out: none of the damaged chunk's.
  std::size_t in_first = 0;
  for (const auto end : s.message_ends) in_first += end <= s.summary.chunk_indexes.at(0).chunk_start_offset + s.summary.chunk_indexes.at(0).chunk_length;
  EXPECT_EQ(got.size(), in_first);
}

TEST(McapDamaged, SummaryCorruptionIsCaughtByBothReaders)
{
  TempDir dir("summary_crc");
  const Sample s = make_sample(dir);
  auto bad = s.bytes;
  // In the last ChunkIndex record (its uncompressed_size): only the CRC can tell.
  bad[s.summary.footer.summary_offset_start - 5] ^= 0x10;
  std::optional<FormatError> error;
  EXPECT_EQ(read_all(bad, &error).size(), s.messages.size());
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), FormatError::Kind::Corrupt);
  EXPECT_NE(std::string(error->what()).find("summary CRC mismatch"), std::string::npos) << error->what();
  test::write_bytes(dir.file("bad.mcap"), bad.data(), bad.size());
  try {
    read_summary(dir.file("bad.mcap"));
    FAIL() << "read_summary accepted a corrupt summary";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.kind(), FormatError::Kind::Corrupt);
    EXPECT_EQ(e.offset(), s.summary.footer.summary_start);
  }
}

TEST(McapDamaged, NotAnMcapFile)
{
  const std::string text = "hello, this is not an MCAP file at all";
  std::optional<FormatError> error;
  read_all(std::vector<std::uint8_t>(text.begin(), text.end()), &error);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), FormatError::Kind::Corrupt);
  EXPECT_EQ(error->offset(), 0u);
}

TEST(McapRecover, TruncationAtEveryOffsetRecoversExactlyTheCompletelyWrittenMessages)
{
  TempDir dir("recover");
  const Sample s = make_sample(dir);
  const std::uint64_t header_end = 8 + kRecordPrefixSize + load_u64(&s.bytes[9]);
  for (std::size_t cut = 0; cut < s.bytes.size(); cut += (cut < 200 ? 1 : 3)) {
    const auto in = dir.file("cut.mcap");
    const auto out = dir.file("recovered.mcap");
    test::write_bytes(in, s.bytes.data(), cut);
    std::filesystem::remove(out);
    RecoveryReport report;
    try {
      report = recover(in, out);
    } catch (const FormatError& e) {
      EXPECT_LT(cut, header_end) << "recover refused a file with a complete Header, cut at " << cut << ": " << e.what();
      continue;
    }
    ASSERT_GE(cut, header_end);
    std::size_t expected = 0;
    while (expected < s.message_ends.size() && s.message_ends[expected] <= cut) ++expected;
    EXPECT_EQ(report.messages_recovered, expected) << "cut " << cut << ": " << report.describe();
    EXPECT_FALSE(report.input_complete);
    EXPECT_LE(report.cut_offset, cut);
    EXPECT_EQ(report.input_size, cut);

    // The output is a complete indexed file with those messages, byte-equal.
    IndexedReader reader(out);
    ASSERT_TRUE(reader.summary().statistics);
    EXPECT_EQ(reader.summary().statistics->message_count, expected);
    std::size_t i = 0;
    reader.for_each_message([&](const Message& m, const Channel& c) {
      ASSERT_LT(i, expected);
      EXPECT_EQ(m.data, s.messages[i].data);
      EXPECT_EQ(m.log_time, s.messages[i].log_time);
      EXPECT_EQ(c.topic, s.summary.channels.at(s.messages[i].channel_id).topic);
      ++i;
    });
    EXPECT_EQ(i, expected);
    EXPECT_EQ(verify(out), expected);
  }
}

TEST(McapRecover, CompleteFileIsCopiedWhole)
{
  TempDir dir("recover_complete");
  const Sample s = make_sample(dir);
  const RecoveryReport report = recover(dir.file("sample.mcap"), dir.file("copy.mcap"));
  EXPECT_TRUE(report.input_complete);
  EXPECT_EQ(report.messages_recovered, s.messages.size());
  EXPECT_EQ(report.channels, 3u);  // the silent channel too
  EXPECT_EQ(report.schemas, 2u);
  const Summary copy = read_summary(dir.file("copy.mcap"));
  EXPECT_EQ(copy.channels.size(), 3u);
  EXPECT_EQ(copy.channels.at(1).metadata, s.summary.channels.at(1).metadata);
  EXPECT_THROW(recover(dir.file("sample.mcap"), dir.file("sample.mcap")), std::invalid_argument);
}

TEST(McapRecover, StopsBeforeACorruptChunk)
{
  TempDir dir("recover_corrupt");
  const Sample s = make_sample(dir);
  const ChunkIndex& third = s.summary.chunk_indexes.at(2);
  auto bad = s.bytes;
  bad[third.chunk_start_offset + 60] ^= 0xFF;
  test::write_bytes(dir.file("bad.mcap"), bad.data(), bad.size());
  const RecoveryReport report = recover(dir.file("bad.mcap"), dir.file("out.mcap"));
  EXPECT_FALSE(report.input_complete);
  EXPECT_EQ(report.cut_offset, third.chunk_start_offset);
  std::size_t before = 0;
  for (const auto end : s.message_ends) before += end <= third.chunk_start_offset;
  EXPECT_EQ(report.messages_recovered, before);
  EXPECT_EQ(verify(dir.file("out.mcap")), before);
}

}  // namespace
}  // namespace curvetrack::mcap
