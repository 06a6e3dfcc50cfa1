// Files as other MCAP writers make them (built record by record): schemas and channels inside
// chunks, extension records, no CRCs, no summary, compressed chunks.
#include <gtest/gtest.h>

#include "mcap/records.hpp"
#include "mcap/stream_reader.hpp"

namespace curvetrack::mcap {
namespace {

std::vector<std::uint8_t> chunk(const std::vector<std::uint8_t>& records, const std::string& compression = "")
{
  ChunkHeader h;
  h.message_start_time = 1;
  h.message_end_time = 3;
  h.uncompressed_size = records.size();
  h.uncompressed_crc = 0;  // "not computed"
  h.compression = compression;
  h.records_size = records.size();
  std::vector<std::uint8_t> out;
  append_chunk_prefix(out, h);
  out.insert(out.end(), records.begin(), records.end());
  return out;
}

std::vector<std::uint8_t> start_file()
{
  std::vector<std::uint8_t> f(kMagic.begin(), kMagic.end());
  append_record(f, Header{"ros2", "some other writer"});
  return f;
}

void end_file(std::vector<std::uint8_t>& f)
{
  append_record(f, DataEnd{0});
  append_record(f, Footer{0, 0, 0});
  f.insert(f.end(), kMagic.begin(), kMagic.end());
}

Message message(std::uint16_t channel, std::uint64_t time, std::vector<std::uint8_t> data)
{
  Message m;
  m.channel_id = channel;
  m.sequence = static_cast<std::uint32_t>(time);
  m.log_time = time;
  m.publish_time = time;
  m.data = std::move(data);
  return m;
}

TEST(McapForeignFiles, SchemasAndChannelsInsideChunksAndUnknownRecords)
{
  std::vector<std::uint8_t> first;
  append_record(first, Schema{7, "pkg::Type", "omgidl", "struct Type { long x; };"});
  append_record(first, Channel{0, 7, "/a", "cdr", {}});  // channel id 0 is legal
  append_record(first, message(0, 1, {1, 2, 3}));
  append_record(first, message(0, 2, {}));
  std::vector<std::uint8_t> second;
  append_record(second, message(0, 3, {9}));

  auto f = start_file();
  const auto c1 = chunk(first);
  f.insert(f.end(), c1.begin(), c1.end());
  append_record(f, MessageIndex{0, {{1, 0}}});
  const std::vector<std::uint8_t> extension = {0x80, 3, 0, 0, 0, 0, 0, 0, 0, 'x', 'y', 'z'};  // an application record
  f.insert(f.end(), extension.begin(), extension.end());
  const auto c2 = chunk(second);
  f.insert(f.end(), c2.begin(), c2.end());
  end_file(f);

  StreamReader reader(f, "foreign.mcap");
  std::vector<Message> got;
  Message m;
  while (reader.next(m)) got.push_back(m);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].data, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_TRUE(got[1].data.empty());
  EXPECT_EQ(got[2].data, (std::vector<std::uint8_t>{9}));
  EXPECT_EQ(reader.header().profile, "ros2");
  EXPECT_EQ(reader.channel(0).topic, "/a");
  EXPECT_EQ(reader.schemas().at(7).name, "pkg::Type");
  EXPECT_EQ(reader.chunk_count(), 2u);
}

TEST(McapForeignFiles, CompressedChunkIsUnsupportedWithItsOffset)
{
  std::vector<std::uint8_t> records = {0x28, 0xB5, 0x2F, 0xFD};  // (not really zstd data)
  auto f = start_file();
  const std::uint64_t chunk_offset = f.size();
  const auto c = chunk(records, "zstd");
  f.insert(f.end(), c.begin(), c.end());
  end_file(f);
  StreamReader reader(f, "zstd.mcap");
  Message m;
  try {
    reader.next(m);
    FAIL() << "a zstd chunk was read";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.kind(), FormatError::Kind::Unsupported);
    EXPECT_EQ(e.offset(), chunk_offset);
    EXPECT_NE(std::string(e.what()).find("zstd"), std::string::npos);
  }
}

TEST(McapForeignFiles, MessageBeforeItsChannelIsCorrupt)
{
  auto f = start_file();
  const std::uint64_t offset = f.size();
  append_record(f, message(5, 1, {1}));
  end_file(f);
  StreamReader reader(f, "orphan.mcap");
  Message m;
  try {
    reader.next(m);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.kind(), FormatError::Kind::Corrupt);
    EXPECT_EQ(e.offset(), offset);
  }
}

}  // namespace
}  // namespace curvetrack::mcap
