// The topic contract over real processes and Fast DDS (localhost profile): every IDL type crosses
// from one process to another field for field; latched samples reach late joiners; incompatible
// QoS is reported; both processes stop cleanly on SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <memory>

#include "dds/message_types.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

std::unique_ptr<ChildProcess> probe(std::vector<std::string> args)
{
  args.insert(args.begin(), bin("curvetrack-dds-probe"));
  return std::make_unique<ChildProcess>(std::move(args));
}

// Starts a listener and a talker over volatile QoS and lets the talker publish only once the
// listener's readers have matched it (each side sees the match on its own).
struct MatchedPair {
  std::unique_ptr<ChildProcess> listener;
  std::unique_ptr<ChildProcess> talker;
};

MatchedPair start_matched(std::vector<std::string> listen_args, std::vector<std::string> talk_args)
{
  const std::string go = curvetrack::test::make_temp_dir("curvetrack-go") + "/go";
  listen_args.insert(listen_args.begin(), {"listen", "--wait-publishers", "1"});
  talk_args.insert(talk_args.begin(), {"talk", "--wait-subscribers", "1", "--go-file", go});
  MatchedPair pair{probe(listen_args), probe(talk_args)};
  if (pair.listener->wait_for_output("matched", 30s)) std::ofstream(go) << "go\n";
  return pair;
}

}  // namespace

TEST(DdsContract, EveryTypeCrossesProcessesFieldForField)
{
  // Reliable, volatile: the talker waits for the match, so nothing is published into the void.
  auto [listener_ptr, talker_ptr] =
      start_matched({"--types", "all", "--qos", "reliable", "--seed", "7", "--count", "3"},
                    {"--types", "all", "--qos", "reliable", "--seed", "7", "--count", "3", "--stay"});
  ChildProcess& listener = *listener_ptr;
  ChildProcess& talker = *talker_ptr;
  const auto rc = listener.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << listener.describe();
  EXPECT_EQ(*rc, 0) << listener.describe() << talker.describe();
  const std::string out = listener.output();
  std::vector<std::string> types;  // every topic type of idl/, from the DDS layer's own list
  curvetrack::dds::for_each_message_type(
      [&](auto tag) { types.push_back(curvetrack::dds::MessageTraits<typename decltype(tag)::type>::kName); });
  ASSERT_EQ(types.size(), 16u);
  for (const std::string& type : types) {
    for (int k = 0; k < 3; ++k)
      EXPECT_NE(out.find(std::string("equal ") + type + " " + std::to_string(k)), std::string::npos)
          << type << " sample " << k << " not received equal\n" << out;
  }
  EXPECT_EQ(out.find("MISMATCH"), std::string::npos) << out;
  talker.signal(SIGTERM);
  EXPECT_EQ(talker.wait_for_exit(5s), std::optional<int>(0)) << talker.describe();
}

TEST(DdsContract, ListenerDetectsADifferentSample)
{
  // The comparison can fail: a talker with another seed sends other field values.
  auto [listener_ptr, talker_ptr] = start_matched({"--types", "Path,Policy", "--seed", "7", "--timeout-ms", "20000"},
                                                  {"--types", "Path,Policy", "--seed", "8", "--stay"});
  ChildProcess& listener = *listener_ptr;
  const auto rc = listener.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << listener.describe();
  EXPECT_EQ(*rc, 1) << listener.describe();
  EXPECT_NE(listener.output().find("MISMATCH"), std::string::npos) << listener.describe();
}

TEST(DdsContract, LateJoinerGetsTheLatchedSample)
{
  auto talker_ptr = probe({"talk", "--types", "Path,Policy", "--qos", "latched", "--seed", "3", "--stay"});
  ChildProcess& talker = *talker_ptr;
  ASSERT_TRUE(talker.wait_for_output("done", 20s)) << talker.describe();
  // Nobody was listening when the samples were written.
  auto listener_ptr = probe({"listen", "--types", "Path,Policy", "--qos", "latched", "--seed", "3"});
  ChildProcess& listener = *listener_ptr;
  const auto rc = listener.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << listener.describe();
  EXPECT_EQ(*rc, 0) << listener.describe() << talker.describe();
  EXPECT_NE(listener.output().find("equal Path 0"), std::string::npos);
  EXPECT_NE(listener.output().find("equal Policy 0"), std::string::npos);
}

TEST(DdsContract, VolatileLateJoinerGetsNothing)
{
  // The counterpart of the latched case: the same talk with reliable volatile QoS is not replayed.
  auto talker_ptr = probe({"talk", "--types", "Path", "--qos", "reliable", "--seed", "3", "--stay"});
  ChildProcess& talker = *talker_ptr;
  ASSERT_TRUE(talker.wait_for_output("done", 20s)) << talker.describe();
  auto listener_ptr = probe({"listen", "--types", "Path", "--qos", "reliable", "--seed", "3", "--timeout-ms", "3000"});
  ChildProcess& listener = *listener_ptr;
  const auto rc = listener.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(*rc, 1) << listener.describe();
  EXPECT_NE(listener.output().find("missing Path got 0"), std::string::npos) << listener.describe();
}

TEST(DdsContract, BestEffortWriterWithReliableReaderIsIncompatible)
{
  auto listener_ptr = probe({"listen", "--types", "SimTruth", "--qos", "reliable", "--expect-incompatible"});
  auto talker_ptr = probe({"talk", "--types", "SimTruth", "--qos", "sensor", "--stay"});
  ChildProcess& listener = *listener_ptr;
  const auto rc = listener.wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << listener.describe();
  EXPECT_EQ(*rc, 0) << listener.describe();
  EXPECT_NE(listener.output().find("incompatible /probe/SimTruth RELIABILITY"), std::string::npos) << listener.describe();
}

TEST(DdsContract, BothProcessesStopCleanlyOnSigtermWithinTwoSeconds)
{
  auto [listener_ptr, talker_ptr] = start_matched({"--types", "all", "--stay"}, {"--types", "all", "--stay"});
  ChildProcess& listener = *listener_ptr;
  ChildProcess& talker = *talker_ptr;
  ASSERT_TRUE(listener.wait_for_output("all-equal", 30s)) << listener.describe();
  ASSERT_TRUE(talker.wait_for_output("done", 30s)) << talker.describe();
  listener.signal(SIGTERM);
  talker.signal(SIGTERM);
  // 2 s is the requirement, not a speed measurement: a hang or a crash fails it.
  EXPECT_EQ(listener.wait_for_exit(2s), std::optional<int>(0)) << listener.describe();
  EXPECT_EQ(talker.wait_for_exit(2s), std::optional<int>(0)) << talker.describe();
}

TEST(DdsContract, BadProfileFileIsAClearErrorWithExitCode2)
{
  auto talker_ptr = probe({"talk", "--dds-profile", "/nonexistent/profile.xml"});
  ChildProcess& talker = *talker_ptr;
  EXPECT_EQ(talker.wait_for_exit(10s), std::optional<int>(2)) << talker.describe();
  EXPECT_NE(talker.errors().find("/nonexistent/profile.xml"), std::string::npos) << talker.describe();
}
