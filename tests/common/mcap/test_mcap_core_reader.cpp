// An independent implementation checks ours both ways: @mcap/core (Foxglove's TypeScript MCAP
// library, pinned in tests/tools/package.json), through tests/tools/mcap_check.mjs, must see the
// channels, schema names and encodings, QoS metadata, per-channel counts and payload bytes that we
// wrote, with its indexed and its streaming reader; and our readers must accept, CRCs included,
// what its writer wrote (tests/tools/mcap_write_sample.mjs). Skipped when node or the package is
// not installed (install: `cd tests/tools && npm ci`).
#include <gtest/gtest.h>

#include <filesystem>

#include "mcap/crc32.hpp"
#include "mcap/indexed_reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/stream_reader.hpp"
#include "mcap_test_util.hpp"
#include "support/command.hpp"

namespace curvetrack::mcap {
namespace {

using test::Expected;
using test::TempDir;
using curvetrack::test::CommandResult;

const std::string kToolsDir = curvetrack::test::tools_dir();
CommandResult run(const std::string& command) { return curvetrack::test::run_command(command); }

std::string quote(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The JSON mcap_check.mjs prints for a file holding exactly `e` (see its header for the layout).
std::string expected_json(const Expected& e, std::size_t chunk_count)
{
  std::map<std::string, std::string> channels;  // by topic, as the script sorts them
  std::map<std::string, std::pair<std::uint64_t, Crc32>> tally;
  for (const auto& c : e.channels) {
    std::string j = "{\"topic\":" + quote(c.topic) + ",\"schemaName\":" + quote(c.schema_name) +
                    ",\"schemaEncoding\":\"omgidl\",\"messageEncoding\":\"cdr\",\"metadata\":{";
    bool first = true;
    for (const auto& [k, v] : c.metadata) {
      j += (first ? "" : ",") + quote(k) + ":" + quote(v);
      first = false;
    }
    channels[c.topic] = j + "}}";
    tally[c.topic];
  }
  for (const auto& m : e.messages) {
    auto& t = tally[e.channels.at(m.channel_id - 1).topic];
    ++t.first;
    t.second.update(m.data.data(), m.data.size());
  }
  std::string channel_list;
  std::string counts;
  std::string messages;
  for (const auto& [topic, j] : channels) {
    const auto& t = tally.at(topic);
    const char* sep = channel_list.empty() ? "" : ",";
    channel_list += sep + j;
    counts += sep + quote(topic) + ":" + std::to_string(t.first);
    messages += sep + quote(topic) + ":{\"count\":" + std::to_string(t.first) +
                ",\"payloadCrc\":" + std::to_string(t.first ? t.second.value() : 0u) + "}";
  }
  const std::string head = "\"profile\":\"\",\"library\":\"curvetrack\",\"channels\":[" + channel_list + "]";
  return "{\"indexed\":{" + head + ",\"statisticsMessageCount\":" + std::to_string(e.messages.size()) +
         ",\"statisticsChannelCounts\":{" + counts + "},\"chunkCount\":" + std::to_string(chunk_count) +
         ",\"messages\":{" + messages + "}},\"stream\":{" + head + ",\"messages\":{" + messages + "}}}\n";
}

std::size_t read_summary_chunk_count(const std::string& file) { return read_summary(file).chunk_indexes.size(); }

CommandResult check(const std::string& file) { return run("node " + kToolsDir + "/mcap_check.mjs " + file + " 2>&1"); }

TEST(McapCoreReader, OpensOurRecordingsAndSeesWhatWasWritten)
{
  const std::string missing = curvetrack::test::missing_independent_mcap_reader();
  if (!missing.empty()) GTEST_SKIP() << "independent MCAP reader unavailable: " << missing;
  TempDir dir("mcap_core");
  for (const std::uint64_t chunk_size : {1024ull, 1ull << 20}) {
    WriterOptions options;
    options.chunk_size = chunk_size;
    const auto file = dir.file("rec_" + std::to_string(chunk_size) + ".mcap");
    const Expected e = test::write_sample(file, 300, options);
    const auto chunks = read_summary_chunk_count(file);
    const CommandResult r = check(file);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, expected_json(e, chunks)) << "chunk_size " << chunk_size;
  }
}

TEST(McapCoreReader, OpensARecoveredRecording)
{
  const std::string missing = curvetrack::test::missing_independent_mcap_reader();
  if (!missing.empty()) GTEST_SKIP() << "independent MCAP reader unavailable: " << missing;
  TempDir dir("mcap_core_recovered");
  WriterOptions options;
  options.chunk_size = 2048;
  Expected e = test::write_sample(dir.file("full.mcap"), 200, options);
  // Cut it at two thirds, as a SIGKILL would: no summary, a partial chunk at the end.
  const auto bytes = test::read_bytes(dir.file("full.mcap"));
  test::write_bytes(dir.file("cut.mcap"), bytes.data(), bytes.size() * 2 / 3);
  EXPECT_NE(check(dir.file("cut.mcap")).status, 0) << "the independent reader accepted a cut file";

  const RecoveryReport report = recover(dir.file("cut.mcap"), dir.file("recovered.mcap"));
  ASSERT_GT(report.messages_recovered, 0u);
  ASSERT_LT(report.messages_recovered, e.messages.size());
  e.messages.resize(report.messages_recovered);
  const CommandResult r = check(dir.file("recovered.mcap"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, expected_json(e, read_summary_chunk_count(dir.file("recovered.mcap"))));
}

TEST(McapCoreReader, OurReadersAcceptFilesFromMcapCoresWriter)
{
  const std::string missing = curvetrack::test::missing_independent_mcap_reader();
  if (!missing.empty()) GTEST_SKIP() << "independent MCAP writer unavailable: " << missing;
  TempDir dir("mcap_core_writer");
  const auto file = dir.file("foreign.mcap");
  const auto r = run("node " + kToolsDir + "/mcap_write_sample.mjs " + file + " 300 2>&1");
  ASSERT_EQ(r.status, 0) << r.out;

  auto expected_data = [](std::uint32_t i) {
    std::vector<std::uint8_t> d(i % 50);
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = static_cast<std::uint8_t>((i * 7 + k) & 0xff);
    return d;
  };
  StreamReader stream(file);  // checks chunk, data-section and summary CRCs as computed by @mcap/core
  Message m;
  std::uint32_t i = 0;
  while (stream.next(m)) {
    ASSERT_EQ(m.sequence, i);
    EXPECT_EQ(m.log_time, 1000u + 10u * i);
    EXPECT_EQ(stream.channel(m.channel_id).topic, i % 3 == 0 ? "/a" : "/b");
    EXPECT_EQ(m.data, expected_data(i));
    ++i;
  }
  EXPECT_EQ(i, 300u);
  EXPECT_EQ(stream.header().library, "mcap_write_sample");
  ASSERT_TRUE(stream.statistics());
  EXPECT_EQ(stream.statistics()->message_count, 300u);

  IndexedReader indexed(file);
  ASSERT_EQ(indexed.summary().schemas.size(), 1u);
  EXPECT_EQ(indexed.summary().schemas.begin()->second.name, "pkg::msg::A");
  std::map<std::string, std::map<std::string, std::string>> metadata;
  for (const auto& [id, c] : indexed.summary().channels) metadata[c.topic] = c.metadata;
  EXPECT_EQ(metadata["/a"], (std::map<std::string, std::string>{{"k", "v"}}));
  EXPECT_TRUE(metadata["/b"].empty());
  std::uint32_t n = 0;
  indexed.for_each_message([&](const Message& msg, const Channel&) { EXPECT_EQ(msg.sequence, n++); });
  EXPECT_EQ(n, 300u);
}

}  // namespace
}  // namespace curvetrack::mcap
