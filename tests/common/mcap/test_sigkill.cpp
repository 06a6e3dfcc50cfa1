// A writer process killed with SIGKILL: what it had written in completed chunks stays readable, and
// recover() turns the file into a complete indexed one.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mcap/indexed_reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/stream_reader.hpp"
#include "mcap_test_util.hpp"

namespace curvetrack::mcap {
namespace {

TEST(McapSigkill, CompletedChunksSurviveAndRecoverKeepsThem)
{
  test::TempDir dir("sigkill");
  const auto path = dir.file("killed.mcap");
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child: records until it has completed 5 chunks, reports how many messages those hold,
    // keeps a half-full chunk open and waits to be killed.
    ::close(pipe_fds[0]);
    try {
      WriterOptions options;
      options.chunk_size = 4096;
      Writer writer(path, options);
      const auto channel = writer.add_channel(writer.add_schema("T", "omgidl", "struct T { long x; };"), "/t", "cdr");
      std::uint64_t in_completed_chunks = 0;
      for (std::uint32_t i = 0;; ++i) {
        const auto p = test::payload(i, 100);
        const auto before = writer.statistics().chunk_count;
        writer.write(channel, i, 1000 + i, 1000 + i, p.data(), p.size());
        if (writer.statistics().chunk_count != before) in_completed_chunks = i + 1;
        if (writer.statistics().chunk_count == 5 && i + 1 == in_completed_chunks + 10) break;
      }
      if (::write(pipe_fds[1], &in_completed_chunks, sizeof in_completed_chunks) != sizeof in_completed_chunks) ::_exit(3);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(4);  // never return into the test runner from the child
    }
  }
  ::close(pipe_fds[1]);
  std::uint64_t reported = 0;
  ASSERT_EQ(::read(pipe_fds[0], &reported, sizeof reported), static_cast<ssize_t>(sizeof reported));
  ::close(pipe_fds[0]);
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GT(reported, 0u);

  // A streaming reader gets every message of the completed chunks, then a clear truncation error.
  StreamReader reader(path);
  Message m;
  std::uint64_t read = 0;
  try {
    while (reader.next(m)) {
      EXPECT_EQ(m.data, test::payload(static_cast<std::uint32_t>(read), 100));
      ++read;
    }
    FAIL() << "a killed recording read as complete";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.kind(), FormatError::Kind::Truncated);
    EXPECT_NE(std::string(e.what()).find("did not close it"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read, reported);
  EXPECT_THROW(read_summary(path), FormatError);  // no summary: not indexed

  const RecoveryReport report = recover(path, dir.file("recovered.mcap"));
  EXPECT_EQ(report.messages_recovered, reported) << report.describe();
  EXPECT_EQ(report.cut_offset, report.input_size);  // killed between chunks: nothing partial
  IndexedReader indexed(dir.file("recovered.mcap"));
  ASSERT_TRUE(indexed.summary().statistics);
  EXPECT_EQ(indexed.summary().statistics->message_count, reported);
  EXPECT_EQ(indexed.summary().channels.at(1).topic, "/t");
}

}  // namespace
}  // namespace curvetrack::mcap
