// curvetrack-mcap-info as a user runs it: a summary of a good file, exit 2 with the byte offset on a
// cut or corrupt one.
#include <gtest/gtest.h>


#include "mcap_test_util.hpp"
#include "support/command.hpp"

namespace curvetrack::mcap {
namespace {

curvetrack::test::CommandResult info(const std::string& args)
{
  return curvetrack::test::run_command(std::string(CURVETRACK_BIN_DIR) + "/curvetrack-mcap-info " + args + " 2>&1");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(McapInfo, SummarisesAGoodRecording)
{
  test::TempDir dir("info");
  WriterOptions options;
  options.chunk_size = 1024;
  test::write_sample(dir.file("a.mcap"), 30, options);
  for (const std::string flags : {"", " --verify"}) {
    const auto r = info(dir.file("a.mcap") + flags);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "messages: 30 in ")) << r.out;
    EXPECT_TRUE(contains(r.out, "[1] curvetrack_msgs::msg::Path (omgidl")) << r.out;
    EXPECT_TRUE(contains(r.out, "[1] /uav1/mission/path  curvetrack_msgs::msg::Path  cdr  10 messages")) << r.out;
    EXPECT_TRUE(contains(r.out, "[2] /uav1/state  curvetrack_msgs::msg::VehicleState  cdr  20 messages")) << r.out;
    EXPECT_TRUE(contains(r.out, "[3] /uav2/state  curvetrack_msgs::msg::VehicleState  cdr  0 messages")) << r.out;
    EXPECT_TRUE(contains(r.out, "reliability=best_effort")) << r.out;
    EXPECT_TRUE(contains(r.out, "start:    1700000000.000000000 s (2023-11-14T22:13:20Z)")) << r.out;
    EXPECT_TRUE(contains(r.out, "duration: 0.290 s")) << r.out;
  }
}

TEST(McapInfo, ExitsWithTwoAndTheOffsetOnACutOrCorruptFile)
{
  test::TempDir dir("info_bad");
  WriterOptions options;
  options.chunk_size = 1024;
  test::write_sample(dir.file("a.mcap"), 30, options);
  auto bytes = test::read_bytes(dir.file("a.mcap"));

  test::write_bytes(dir.file("cut.mcap"), bytes.data(), 2000);
  auto r = info(dir.file("cut.mcap"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "truncated MCAP at byte offset ")) << r.out;

  bytes[1500] ^= 0xFF;  // inside the second chunk
  test::write_bytes(dir.file("corrupt.mcap"), bytes.data(), bytes.size());
  r = info(dir.file("corrupt.mcap") + " --verify");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "corrupt MCAP at byte offset ")) << r.out;

  r = info(dir.file("missing.mcap"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "cannot open")) << r.out;
  EXPECT_EQ(info("").status, 2);
  EXPECT_EQ(info("--bogus x").status, 2);
}

}  // namespace
}  // namespace curvetrack::mcap
