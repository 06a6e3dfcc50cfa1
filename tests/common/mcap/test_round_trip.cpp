// Writer -> our readers: everything written comes back, byte for byte and in order.
#include <gtest/gtest.h>

#include <thread>

#include "mcap/indexed_reader.hpp"
#include "mcap/stream_reader.hpp"
#include "mcap_test_util.hpp"

namespace curvetrack::mcap {
namespace {

using test::Expected;
using test::TempDir;

void expect_same_message(const Message& got, const Message& want, std::size_t i)
{
  EXPECT_EQ(got.channel_id, want.channel_id) << "message " << i;
  EXPECT_EQ(got.sequence, want.sequence) << "message " << i;
  EXPECT_EQ(got.log_time, want.log_time) << "message " << i;
  EXPECT_EQ(got.publish_time, want.publish_time) << "message " << i;
  EXPECT_EQ(got.data, want.data) << "message " << i;
}

TEST(McapRoundTrip, StreamReaderReturnsEverythingWritten)
{
  TempDir dir("round_trip");
  WriterOptions options;
  options.chunk_size = 1024;  // several chunks
  const Expected e = test::write_sample(dir.file("a.mcap"), 100, options);

  StreamReader reader(dir.file("a.mcap"));
  std::vector<Message> got;
  Message m;
  while (reader.next(m)) got.push_back(m);

  EXPECT_EQ(reader.header().profile, "");
  EXPECT_EQ(reader.header().library, "curvetrack");
  ASSERT_EQ(reader.schemas().size(), 2u);
  EXPECT_EQ(reader.schemas().at(1).name, "curvetrack_msgs::msg::Path");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  EXPECT_EQ(reader.schemas().at(1).data, test::kPathIdl);
  EXPECT_EQ(reader.schemas().at(2).data, test::kStateIdl);
  ASSERT_EQ(reader.channels().size(), 3u);
  for (std::size_t i = 0; i < e.channels.size(); ++i) {
    const Channel& c = reader.channel(static_cast<std::uint16_t>(i + 1));
    EXPECT_EQ(c.topic, e.channels[i].topic);
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_EQ(c.metadata, e.channels[i].metadata);
    EXPECT_EQ(reader.schemas().at(c.schema_id).name, e.channels[i].schema_name);
  }
  ASSERT_EQ(got.size(), e.messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same_message(got[i], e.messages[i], i);

  // The summary, as a streaming reader sees it at the end.
  EXPECT_TRUE(reader.has_data_end());
  ASSERT_TRUE(reader.statistics().has_value());
  EXPECT_EQ(reader.statistics()->message_count, 100u);
  EXPECT_EQ(reader.statistics()->channel_message_counts.at(1), 34u);
  EXPECT_EQ(reader.statistics()->channel_message_counts.at(2), 66u);
  EXPECT_EQ(reader.statistics()->channel_message_counts.at(3), 0u);
  EXPECT_GT(reader.chunk_count(), 3u);
  EXPECT_EQ(reader.chunk_indexes().size(), reader.chunk_count());
  EXPECT_EQ(reader.statistics()->chunk_count, reader.chunk_count());
}

TEST(McapRoundTrip, IndexedReaderSeesTheSummaryAndMessagesInTimeOrder)
{
  TempDir dir("indexed");
  WriterOptions options;
  options.chunk_size = 700;
  const Expected e = test::write_sample(dir.file("a.mcap"), 60, options);

  IndexedReader reader(dir.file("a.mcap"));
  const Summary& s = reader.summary();
  EXPECT_EQ(s.header.library, "curvetrack");
  ASSERT_EQ(s.schemas.size(), 2u);
  ASSERT_EQ(s.channels.size(), 3u);
  EXPECT_EQ(s.channels.at(2).metadata, e.channels[1].metadata);
  ASSERT_TRUE(s.statistics);
  EXPECT_EQ(s.statistics->message_count, 60u);
  EXPECT_EQ(s.statistics->schema_count, 2u);
  EXPECT_EQ(s.statistics->channel_count, 3u);
  EXPECT_EQ(s.statistics->message_start_time, e.messages.front().log_time);
  EXPECT_EQ(s.statistics->message_end_time, e.messages.back().log_time);
  EXPECT_EQ(s.chunk_indexes.size(), s.statistics->chunk_count);
  EXPECT_GE(s.summary_offsets.size(), 4u);  // Schema, Channel, Statistics, ChunkIndex groups

  std::vector<Message> got;
  reader.for_each_message([&](const Message& m, const Channel&) { got.push_back(m); });
  ASSERT_EQ(got.size(), e.messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same_message(got[i], e.messages[i], i);

  std::size_t on_path = 0;
  reader.for_each_message(
      [&](const Message& m, const Channel& c) {
        EXPECT_EQ(c.topic, "/uav1/mission/path");
        EXPECT_EQ(m.channel_id, 1u);
        ++on_path;
      },
      {"/uav1/mission/path"});
  EXPECT_EQ(on_path, 20u);
}

TEST(McapRoundTrip, IndexedReaderMergesOutOfOrderLogTimes)
{
  TempDir dir("merge");
  WriterOptions options;
  options.chunk_size = 200;
  std::vector<std::uint64_t> times = {50, 10, 40, 20, 30, 60, 5, 70, 55, 65};
  {
    Writer w(dir.file("a.mcap"), options);
    const auto ch = w.add_channel(0, "/t", "cdr");
    for (std::size_t i = 0; i < times.size(); ++i) {
      const auto p = test::payload(static_cast<std::uint32_t>(i), 60);
      w.write(ch, static_cast<std::uint32_t>(i), times[i], times[i], p.data(), p.size());
    }
    w.close();
  }
  IndexedReader reader(dir.file("a.mcap"));
  std::vector<std::uint64_t> got;
  reader.for_each_message([&](const Message& m, const Channel&) { got.push_back(m.log_time); });
  auto sorted = times;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(got, sorted);
}

TEST(McapRoundTrip, EmptyRecordingIsValid)
{
  TempDir dir("empty");
  { Writer w(dir.file("a.mcap")); }  // the destructor closes it
  StreamReader reader(dir.file("a.mcap"));
  Message m;
  EXPECT_FALSE(reader.next(m));
  ASSERT_TRUE(reader.statistics());
  EXPECT_EQ(reader.statistics()->message_count, 0u);
  const Summary s = read_summary(dir.file("a.mcap"));
  EXPECT_TRUE(s.channels.empty());
  EXPECT_TRUE(s.chunk_indexes.empty());
}

TEST(McapRoundTrip, ConcurrentWritersLoseNothingAndKeepEachThreadsOrder)
{
  TempDir dir("threads");
  WriterOptions options;
  options.chunk_size = 4096;
  constexpr int kThreads = 4;
  constexpr int kPerThread = 500;
  {
    Writer w(dir.file("a.mcap"), options);
    std::vector<std::uint16_t> channels;
    for (int t = 0; t < kThreads; ++t) channels.push_back(w.add_channel(0, "/t" + std::to_string(t), "cdr"));
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        for (int i = 0; i < kPerThread; ++i) {
          const auto p = test::payload(static_cast<std::uint32_t>(t * 100000 + i), 30);
          w.write(channels[t], static_cast<std::uint32_t>(i), 1000 + i, 1000 + i, p.data(), p.size());
        }
      });
    for (auto& th : threads) th.join();
    EXPECT_EQ(w.statistics().message_count, static_cast<std::uint64_t>(kThreads * kPerThread));
    w.close();
  }
  StreamReader reader(dir.file("a.mcap"));
  std::map<std::uint16_t, std::uint32_t> next_sequence;
  Message m;
  while (reader.next(m)) {
    const auto t = m.channel_id - 1;
    EXPECT_EQ(m.sequence, next_sequence[m.channel_id]++);
    EXPECT_EQ(m.data, test::payload(static_cast<std::uint32_t>(t * 100000 + m.sequence), 30));
  }
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(next_sequence[static_cast<std::uint16_t>(t + 1)], kPerThread);
}

TEST(McapWriter, RejectsBadUse)
{
  TempDir dir("bad_use");
  WriterOptions tiny;
  tiny.chunk_size = 1;
  EXPECT_THROW(Writer(dir.file("x.mcap"), tiny), std::invalid_argument);
  EXPECT_THROW(Writer(dir.file("no/such/dir/x.mcap")), std::system_error);

  Writer w(dir.file("a.mcap"));
  EXPECT_THROW(w.add_channel(7, "/t", "cdr"), std::invalid_argument);
  const auto s = w.add_schema("T", "omgidl", "struct T { long x; };");
  EXPECT_EQ(w.add_schema("T", "omgidl", "struct T { long x; };"), s);  // deduplicated
  const auto c = w.add_channel(s, "/t", "cdr");
  EXPECT_EQ(w.add_channel(s, "/t", "cdr"), c);
  EXPECT_NE(w.add_channel(s, "/t", "cdr", {{"reliability", "reliable"}}), c);
  const std::uint8_t byte = 1;
  EXPECT_THROW(w.write(99, 0, 0, 0, &byte, 1), std::invalid_argument);
  w.close();
  EXPECT_THROW(w.write(c, 0, 0, 0, &byte, 1), std::logic_error);
  EXPECT_NO_THROW(w.close());  // idempotent
}

TEST(McapWriter, EveryCompletedChunkIsOnDiskBeforeClose)
{
  TempDir dir("durable");
  WriterOptions options;
  options.chunk_size = 512;
  Writer w(dir.file("a.mcap"), options);
  const auto ch = w.add_channel(0, "/t", "cdr");
  for (int i = 0; i < 40; ++i) {
    const auto p = test::payload(static_cast<std::uint32_t>(i), 100);
    w.write(ch, static_cast<std::uint32_t>(i), i, i, p.data(), p.size());
  }
  // The file on disk now (as after a SIGKILL) holds every completed chunk.
  const auto written = w.statistics();
  ASSERT_GT(written.chunk_count, 0u);
  StreamReader reader(test::read_bytes(dir.file("a.mcap")), "killed.mcap");
  Message m;
  std::uint64_t seen = 0;
  try {
    while (reader.next(m)) ++seen;
    FAIL() << "an unclosed file must not read as complete";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.kind(), FormatError::Kind::Truncated);
    EXPECT_EQ(e.offset(), written.bytes_written);
  }
  EXPECT_EQ(reader.chunk_count(), written.chunk_count);
  EXPECT_GT(seen, 0u);
  w.flush();  // now the open chunk is on disk too
  StreamReader after(test::read_bytes(dir.file("a.mcap")), "flushed.mcap");
  std::uint64_t seen_after = 0;
  EXPECT_THROW(
      {
        while (after.next(m)) ++seen_after;
      },
      FormatError);
  EXPECT_EQ(seen_after, 40u);
}

TEST(McapWriter, MaxChunkDurationClosesQuietChunks)
{
  TempDir dir("duration");
  WriterOptions options;
  options.max_chunk_duration_ns = 1'000'000'000;  // 1 s
  Writer w(dir.file("a.mcap"), options);
  const auto ch = w.add_channel(0, "/t", "cdr");
  const std::uint8_t byte = 0;
  for (int i = 0; i < 10; ++i) w.write(ch, 0, static_cast<std::uint64_t>(i) * 400'000'000ull, 0, &byte, 1);
  // Times 0..3.6 s in chunks of at most 1 s: [0,0.8], [1.2,2.0], [2.4,3.2] written, [3.6] open.
  EXPECT_EQ(w.statistics().chunk_count, 3u);
}

}  // namespace
}  // namespace curvetrack::mcap
