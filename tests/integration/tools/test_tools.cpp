// curvetrack-recorder, -replay and -topic over real processes and Fast DDS (localhost profile):
// recordings of the probe's traffic hold exactly what was published (checked by our readers and
// by the independent @mcap/core), a recording with ros2msg schemas decodes in Foxglove's ROS 2
// library as the omgidl one does in its IDL library, recorder -> replay -> recorder keeps every
// payload and its order, a SIGKILLed recording is readable and recoverable, a damaged file is
// refused with its offset, `topic echo --once` prints a sample's fields, and bad arguments exit
// with code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cdr/value_format.hpp"
#include "curvetrack_msgs/msg_text.hpp"
#include "dds/message_pubsub_types.hpp"
#include "dds/message_types.hpp"
#include "mcap/crc32.hpp"
#include "mcap/format_error.hpp"
#include "mcap/indexed_reader.hpp"
#include "mcap/stream_reader.hpp"
#include "support/command.hpp"
#include "support/process.hpp"
#include "support/sample_messages.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;
namespace dds = curvetrack::dds;
namespace mcap = curvetrack::mcap;

namespace {

std::unique_ptr<ChildProcess> start(const std::string& tool, std::vector<std::string> args)
{
  args.insert(args.begin(), bin(tool));
  return std::make_unique<ChildProcess>(std::move(args));
}

std::vector<std::string> all_type_names()
{
  std::vector<std::string> out;
  dds::for_each_message_type([&](auto tag) { out.push_back(dds::MessageTraits<typename decltype(tag)::type>::kName); });
  return out;
}

// Per topic of namespace ns: does a recorded CDR payload decode to the probe's k-th sample?
// Decoded, not compared byte for byte: fastcdr leaves alignment gaps (e.g. after a string,
// before a double) unwritten, so those bytes are whatever the writer's buffer held.
std::map<std::string, std::function<bool(const std::vector<std::uint8_t>&, std::uint32_t)>> sample_checks(
    const std::string& ns, std::uint32_t seed)
{
  std::map<std::string, std::function<bool(const std::vector<std::uint8_t>&, std::uint32_t)>> out;
  dds::for_each_message_type([&](auto tag) {
    using Msg = typename decltype(tag)::type;
    out[ns + "/" + dds::MessageTraits<Msg>::kName] = [seed](const std::vector<std::uint8_t>& bytes, std::uint32_t k) {
      eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
      std::copy(bytes.begin(), bytes.end(), payload.data);
      payload.length = static_cast<std::uint32_t>(bytes.size());
      Msg msg;
      typename dds::MessageTraits<Msg>::PubSubType type;
      return type.deserialize(&payload, &msg) && msg == curvetrack::test::make_sample<Msg>(seed + k);
    };
  });
  return out;
}

// Payloads per topic, in log-time order (per topic this is the order they arrived).
std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads(const std::string& file)
{
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> out;
  mcap::IndexedReader reader(file);
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& c) { out[c.topic].push_back(m.data); });
  return out;
}

using curvetrack::test::CommandResult;
using curvetrack::test::run_command;

const std::string kToolsDir = curvetrack::test::tools_dir();

class Tools : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = curvetrack::test::make_temp_dir("curvetrack-tools"); }
  void TearDown() override
  {
    std::error_code ec;
    if (!HasFailure()) std::filesystem::remove_all(dir_, ec);
  }

  // Records the probe publishing `count` samples of every type (reliable) in namespace ns;
  // returns the file, after the recorder closed it on SIGINT.
  std::string record_probe(const std::string& name, const std::string& ns, std::uint32_t seed, int count,
                           const std::vector<std::string>& recorder_args = {})
  {
    const std::string file = dir_ + "/" + name;
    std::vector<std::string> args = {"-o", file, "--namespaces", ns};
    args.insert(args.end(), recorder_args.begin(), recorder_args.end());
    auto recorder = start("curvetrack-recorder", args);
    EXPECT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
    // The probe publishes (volatile) only once the recorder's readers report the match: each side
    // sees matching on its own.
    const std::string go = file + ".go";
    auto probe = start("curvetrack-dds-probe", {"talk", "--types", "all", "--qos", "reliable", "--ns", ns, "--seed",
                                                std::to_string(seed), "--count", std::to_string(count),
                                                "--wait-subscribers", "1", "--go-file", go, "--timeout-ms", "30000",
                                                "--stay"});
    curvetrack::dds::for_each_message_type([&](auto tag) {
      const std::string topic = ns + "/" + curvetrack::dds::MessageTraits<typename decltype(tag)::type>::kName;
      EXPECT_TRUE(recorder->wait_for_output("matched " + topic + " publishers 1", 40s)) << recorder->describe();
    });
    std::ofstream(go) << "go\n";
    EXPECT_TRUE(probe->wait_for_output("done", 40s)) << probe->describe() << recorder->describe();
    const std::string total = std::to_string(16 * count);
    EXPECT_TRUE(recorder->wait_for_output("received " + total + " written " + total + "\n", 20s))
        << recorder->describe();
    recorder->signal(SIGINT);
    EXPECT_EQ(recorder->wait_for_exit(20s), std::optional<int>(0)) << recorder->describe();
    last_recorder_output_ = recorder->output();
    probe->signal(SIGTERM);
    probe->wait_for_exit(10s);
    return file;
  }

  std::string dir_;
  std::string last_recorder_output_;  // what record_probe's recorder printed
};

}  // namespace

TEST_F(Tools, RecordingHoldsExactlyWhatWasPublishedForTwoIndependentReaders)
{
  const int count = 4;
  const std::string file = record_probe("probe.mcap", "/rec", 21, count);
  const auto checks = sample_checks("/rec", 21);

  // Our indexed reader: 16 channels with omgidl schemas, cdr, QoS metadata, the exact payloads.
  mcap::IndexedReader reader(file);
  const mcap::Summary& s = reader.summary();
  EXPECT_EQ(s.header.profile, "");
  ASSERT_EQ(s.channels.size(), 16u);
  ASSERT_TRUE(s.statistics.has_value());
  EXPECT_EQ(s.statistics->message_count, 16u * count);
  for (const auto& [id, channel] : s.channels) {
    const auto& schema = s.schemas.at(channel.schema_id);
    const std::string type = channel.topic.substr(5);
    EXPECT_EQ(schema.name, "curvetrack_msgs::msg::" + type) << "omgidl: the schema names the IDL struct";
    EXPECT_EQ(schema.encoding, "omgidl");
    EXPECT_NE(schema.data.find("struct " + type), std::string::npos) << schema.data;
    EXPECT_EQ(schema.data.find("#include"), std::string::npos) << "the IDL must be self-contained";
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("reliability"), "reliable");
    EXPECT_EQ(channel.metadata.at("durability"), "volatile");
    EXPECT_EQ(channel.metadata.at("dds_topic"), "rt" + channel.topic);
    EXPECT_EQ(channel.metadata.at("dds_type"), "curvetrack_msgs::msg::dds_::" + type + "_") << "rmw's DDS type name";
    EXPECT_EQ(s.statistics->channel_message_counts.at(id), static_cast<std::uint64_t>(count)) << channel.topic;
  }
  std::map<std::string, mcap::Crc32> got;  // of the bytes on file: the independent reader must agree
  std::map<std::string, std::uint32_t> seen;
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& c) {
    got[c.topic].update(m.data.data(), m.data.size());
    const std::uint32_t k = seen[c.topic]++;
    EXPECT_TRUE(checks.at(c.topic)(m.data, k)) << c.topic << " message " << k << " is not the published sample";
    EXPECT_GE(m.log_time, m.publish_time) << "log time is the receive time, publish time the source timestamp";
    EXPECT_GT(m.publish_time, 0u);
  });
  for (const auto& [topic, check] : checks) EXPECT_EQ(seen[topic], static_cast<std::uint32_t>(count)) << topic;

  // The independent reader (@mcap/core): indexed and streaming.
  if (const std::string why = curvetrack::test::missing_independent_mcap_reader(); !why.empty()) {
    GTEST_SKIP() << "independent MCAP reader not available: " << why;
  }
  const CommandResult r = run_command("node " + kToolsDir + "/mcap_check.mjs '" + file + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::size_t stream_at = r.out.find("\"stream\":");
  ASSERT_NE(stream_at, std::string::npos) << r.out;
  const std::string indexed = r.out.substr(0, stream_at);
  const std::string stream = r.out.substr(stream_at);
  EXPECT_NE(indexed.find("\"profile\":\"\""), std::string::npos) << r.out;
  EXPECT_NE(indexed.find("\"statisticsMessageCount\":" + std::to_string(16 * count)), std::string::npos) << r.out;
  for (const auto& type : all_type_names()) {
    const std::string topic = "/rec/" + type;
    const std::string channel = "{\"topic\":\"" + topic + "\",\"schemaName\":\"curvetrack_msgs::msg::" + type +
                                "\",\"schemaEncoding\":\"omgidl\",\"messageEncoding\":\"cdr\",\"metadata\":{";
    EXPECT_NE(indexed.find(channel), std::string::npos) << channel << "\n" << r.out;
    EXPECT_NE(stream.find(channel), std::string::npos) << channel << "\n" << r.out;
    const std::string tally = "\"" + topic + "\":{\"count\":" + std::to_string(count) +
                              ",\"payloadCrc\":" + std::to_string(got[topic].value()) + "}";
    EXPECT_NE(indexed.find(tally), std::string::npos) << tally << "\n" << r.out;
    EXPECT_NE(stream.find(tally), std::string::npos) << tally << "\n" << r.out;
    EXPECT_NE(indexed.find("\"" + topic + "\":" + std::to_string(count)), std::string::npos)
        << "statistics count of " << topic << "\n" << r.out;
  }
}

TEST_F(Tools, Ros2msgRecordingDecodesFieldForFieldLikeTheOmgidlOneWithFoxglovesLibraries)
{
  // The same samples (the probe's, from one seed) recorded twice: with the default omgidl schemas
  // and with --schema-encoding ros2msg.
  const int count = 3;
  const std::string omgidl = record_probe("omgidl.mcap", "/enc", 33, count);
  const std::string ros2msg = record_probe("ros2msg.mcap", "/enc", 33, count, {"--schema-encoding", "ros2msg"});
  EXPECT_NE(last_recorder_output_.find("(schemas: ros2msg)"), std::string::npos) << last_recorder_output_;
  const auto checks = sample_checks("/enc", 33);

  // Our reader: the ros2 profile, ros2msg schemas built from idl/ros2, rosbag2's QoS metadata, the
  // published payloads.
  mcap::IndexedReader reader(ros2msg);
  const mcap::Summary& s = reader.summary();
  EXPECT_EQ(s.header.profile, "ros2");
  ASSERT_EQ(s.channels.size(), 16u);
  for (const auto& [id, channel] : s.channels) {
    const auto& schema = s.schemas.at(channel.schema_id);
    const std::string type = channel.topic.substr(5);
    EXPECT_EQ(schema.name, "curvetrack_msgs/msg/" + type) << "ros2msg: the ROS 2 interface name";
    EXPECT_EQ(schema.encoding, "ros2msg");
    EXPECT_EQ(schema.data, curvetrack_msgs::ros2msg_schema(schema.name));
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("dds_type"), "curvetrack_msgs::msg::dds_::" + type + "_");
    const std::string& offered = channel.metadata.at("offered_qos_profiles");
    EXPECT_EQ(offered.rfind("- history: 1\n  depth: ", 0), 0u) << offered;
    EXPECT_NE(offered.find("\n  reliability: 1\n  durability: 2\n"), std::string::npos)
        << "the probe's reliable, volatile writer in rmw's numbers\n"
        << offered;
  }
  std::map<std::string, std::uint32_t> seen;
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& c) {
    const std::uint32_t k = seen[c.topic]++;
    EXPECT_TRUE(checks.at(c.topic)(m.data, k)) << c.topic << " message " << k << " is not the published sample";
  });
  for (const auto& [topic, check] : checks) EXPECT_EQ(seen[topic], static_cast<std::uint32_t>(count)) << topic;

  // curvetrack-mcap-info reads it.
  const CommandResult info = run_command(bin("curvetrack-mcap-info") + " '" + ros2msg + "' --verify 2>&1");
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("profile:  \"ros2\""), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("curvetrack_msgs/msg/VehicleState (ros2msg, "), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("      offered_qos_profiles:\n        - history: 1\n"), std::string::npos) << info.out;

  // curvetrack-replay takes the types from the ros2msg schema names: the file replayed into an
  // omgidl recording gives the same payloads and QoS.
  const std::string replayed = dir_ + "/replayed.mcap";
  auto recorder = start("curvetrack-recorder", {"-o", replayed, "--allow", "/enc/*"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
  auto replay = start("curvetrack-replay", {ros2msg, "--fast", "--wait-subscribers", "1"});
  ASSERT_EQ(replay->wait_for_exit(60s), std::optional<int>(0)) << replay->describe() << recorder->describe();
  const std::string total = std::to_string(16 * count);
  ASSERT_TRUE(recorder->wait_for_output("received " + total + " written " + total + "\n", 20s)) << recorder->describe();
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait_for_exit(20s), std::optional<int>(0)) << recorder->describe();
  EXPECT_EQ(payloads(replayed), payloads(ros2msg));
  std::map<std::string, std::map<std::string, std::string>> recorded_metadata, replayed_metadata;
  for (const auto& [id, c] : s.channels) {
    recorded_metadata[c.topic] = c.metadata;
    recorded_metadata[c.topic].erase("offered_qos_profiles");
  }
  for (const auto& [id, c] : mcap::read_summary(replayed).channels) replayed_metadata[c.topic] = c.metadata;
  EXPECT_EQ(replayed_metadata, recorded_metadata);

  // Foxglove's libraries, from the files' schemas alone: rosmsg2-serialization for the ros2msg
  // recording and omgidl-serialization for the omgidl one decode every message alike.
  if (const std::string why = curvetrack::test::missing_independent_message_decoders(); !why.empty()) {
    GTEST_SKIP() << "independent message decoders not available: " << why;
  }
  const CommandResult r =
      run_command("node " + kToolsDir + "/mcap_decode_compare.mjs '" + omgidl + "' '" + ros2msg + "' 2>&1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"files\":[{\"encodings\":[\"omgidl\"],\"profile\":\"\"},"
                       "{\"encodings\":[\"ros2msg\"],\"profile\":\"ros2\"}]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"trailingBytes\":[],\"differences\":[]}"), std::string::npos) << r.out;
  for (const auto& type : all_type_names()) {
    // Every topic with its messages; every message has fields (a header stamp at least).
    const std::string tally = "\"/enc/" + type + "\":{\"count\":" + std::to_string(count) + ",\"leaves\":";
    const std::size_t at = r.out.find(tally);
    ASSERT_NE(at, std::string::npos) << tally << "\n" << r.out;
    EXPECT_GE(std::stoi(r.out.substr(at + tally.size())), 2 * count) << type << "\n" << r.out;
  }
}

TEST_F(Tools, RecordReplayRecordKeepsEveryPayloadInOrder)
{
  const std::string first = record_probe("first.mcap", "/rr", 5, 6);
  const std::string second = dir_ + "/second.mcap";
  auto recorder = start("curvetrack-recorder", {"-o", second, "--allow", "/rr/*"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
  auto replay = start("curvetrack-replay", {first, "--fast", "--wait-subscribers", "1"});
  const auto rc = replay->wait_for_exit(60s);
  ASSERT_EQ(rc, std::optional<int>(0)) << replay->describe() << recorder->describe();
  EXPECT_NE(replay->output().find("replayed 96 messages on 16 topics"), std::string::npos) << replay->describe();
  ASSERT_TRUE(recorder->wait_for_output("received 96 written 96\n", 20s)) << recorder->describe();
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait_for_exit(20s), std::optional<int>(0)) << recorder->describe();

  const auto a = payloads(first);
  const auto b = payloads(second);
  ASSERT_EQ(a.size(), 16u);
  EXPECT_EQ(a, b) << "payloads differ (or their order on a topic)";
  // The QoS travels with the recording: the second file's channels say what the first's did.
  const auto sa = mcap::read_summary(first), sb = mcap::read_summary(second);
  std::map<std::string, std::map<std::string, std::string>> ma, mb;
  for (const auto& [id, c] : sa.channels) ma[c.topic] = c.metadata;
  for (const auto& [id, c] : sb.channels) mb[c.topic] = c.metadata;
  EXPECT_EQ(ma, mb);
}

TEST_F(Tools, RecorderMatchesWriterQosAndFindsNamespacesAtRuntime)
{
  const std::string file = dir_ + "/ns.mcap";
  // Latched before the recorder exists: recorded all the same (transient local reader).
  auto latched = start("curvetrack-dds-probe", {"talk", "--types", "Policy", "--qos", "latched", "--ns", "/vb", "--stay"});
  ASSERT_TRUE(latched->wait_for_output("done", 20s)) << latched->describe();
  auto recorder = start("curvetrack-recorder", {"-o", file, "--namespaces", "/va,/vb", "--deny", "*/Path"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
  // Each side sees the match on its own: the talkers publish (volatile) only once the recorder
  // reports its reader matched, or their samples could go to a reader that does not know them yet.
  const std::string go_va = dir_ + "/go_va", go_vb = dir_ + "/go_vb";
  auto va = start("curvetrack-dds-probe", {"talk", "--types", "Imu", "--qos", "sensor", "--ns", "/va", "--count", "3",
                                           "--wait-subscribers", "1", "--go-file", go_va, "--timeout-ms", "30000", "--stay"});
  ASSERT_TRUE(recorder->wait_for_output("matched /va/Imu publishers 1", 40s)) << recorder->describe();
  std::ofstream(go_va) << "go\n";
  ASSERT_TRUE(va->wait_for_output("done", 40s)) << va->describe() << recorder->describe();
  // Denied by name, and outside the chosen namespaces: never subscribed.
  auto denied = start("curvetrack-dds-probe", {"talk", "--types", "Path", "--qos", "latched", "--ns", "/va", "--stay"});
  auto outside = start("curvetrack-dds-probe", {"talk", "--types", "Imu", "--qos", "sensor", "--ns", "/vc", "--stay"});
  // A vehicle that appears later.
  auto vb = start("curvetrack-dds-probe", {"talk", "--types", "Imu", "--qos", "sensor", "--ns", "/vb", "--count", "2",
                                           "--wait-subscribers", "1", "--go-file", go_vb, "--timeout-ms", "30000", "--stay"});
  ASSERT_TRUE(recorder->wait_for_output("matched /vb/Imu publishers 1", 40s)) << recorder->describe();
  std::ofstream(go_vb) << "go\n";
  ASSERT_TRUE(vb->wait_for_output("done", 40s)) << vb->describe() << recorder->describe();
  ASSERT_TRUE(denied->wait_for_output("done", 20s) && outside->wait_for_output("done", 20s));
  ASSERT_TRUE(recorder->wait_for_output("received 6 written 6\n", 20s)) << recorder->describe();
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait_for_exit(20s), std::optional<int>(0)) << recorder->describe();
  const auto summary = mcap::read_summary(file);
  std::map<std::string, std::map<std::string, std::string>> channels;
  for (const auto& [id, c] : summary.channels) channels[c.topic] = c.metadata;
  ASSERT_EQ(channels.count("/va/Imu"), 1u) << recorder->describe();
  EXPECT_EQ(channels["/va/Imu"].at("reliability"), "best_effort");
  EXPECT_EQ(channels.count("/vb/Imu"), 1u) << "a namespace that appeared later is recorded\n" << recorder->describe();
  EXPECT_EQ(channels.count("/vc/Imu"), 0u) << "outside the chosen namespaces";
  EXPECT_EQ(channels.count("/va/Path"), 0u) << "denied";
  EXPECT_EQ(summary.statistics->message_count, 6u);
  ASSERT_EQ(channels.count("/vb/Policy"), 1u);
  EXPECT_EQ(channels["/vb/Policy"].at("durability"), "transient_local");
  EXPECT_EQ(channels["/vb/Policy"].at("depth"), "1");
}

TEST_F(Tools, SigkilledRecordingIsReadableAndRecovers)
{
  const std::string file = dir_ + "/killed.mcap";
  // UDP only for the process that gets SIGKILLed: dying inside a Fast DDS shared-memory mutex
  // would stall later users of that segment (see docs/deployment.md).
  auto recorder = start("curvetrack-recorder", {"-o", file, "--namespaces", "/kill", "-p", "max_chunk_duration:=0.05",
                                                "--dds-profile",
                                                std::string(CURVETRACK_SOURCE_DIR) + "/deploy/profiles/localhost_udp.xml"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
  auto probe = start("curvetrack-dds-probe", {"talk", "--types", "Path,Imu,VehicleState", "--qos", "reliable", "--ns",
                                              "/kill", "--count", "7", "--wait-subscribers", "1", "--timeout-ms",
                                              "30000", "--stay"});
  ASSERT_TRUE(probe->wait_for_output("done", 40s)) << probe->describe();
  ASSERT_TRUE(recorder->wait_for_output("file holds 21 messages", 20s)) << recorder->describe();
  recorder->signal(SIGKILL);
  ASSERT_EQ(recorder->wait_for_exit(10s), std::optional<int>(128 + SIGKILL));

  // No summary: an indexed reader refuses it, a streaming reader reads every message, then stops
  // at the cut with its offset.
  EXPECT_THROW(mcap::read_summary(file), mcap::FormatError);
  mcap::StreamReader stream(file);
  mcap::Message m;
  std::uint64_t n = 0;
  try {
    while (stream.next(m)) ++n;
    ADD_FAILURE() << "a killed recording cannot end with a footer";
  } catch (const mcap::FormatError& e) {
    EXPECT_EQ(e.kind(), mcap::FormatError::Kind::Truncated) << e.what();
  }
  EXPECT_EQ(n, 21u);

  auto recover = start("curvetrack-recorder", {"--recover", file});
  ASSERT_EQ(recover->wait_for_exit(20s), std::optional<int>(0)) << recover->describe();
  const auto summary = mcap::read_summary(file);
  ASSERT_TRUE(summary.statistics.has_value());
  EXPECT_EQ(summary.statistics->message_count, 21u);
  EXPECT_EQ(summary.channels.size(), 3u);
  EXPECT_EQ(mcap::verify(file), 21u);
  if (curvetrack::test::missing_independent_mcap_reader().empty()) {
    const CommandResult r = run_command("node " + kToolsDir + "/mcap_check.mjs '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("\"statisticsMessageCount\":21"), std::string::npos) << r.out;
  }
}

TEST_F(Tools, ReplayRefusesDamagedFilesNamingTheOffset)
{
  const std::string good = record_probe("good.mcap", "/dmg", 3, 3);
  std::ifstream in(good, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 2000u);

  const std::string truncated = dir_ + "/truncated.mcap";
  std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  auto r1 = start("curvetrack-replay", {truncated, "--fast"});
  EXPECT_EQ(r1->wait_for_exit(20s), std::optional<int>(2)) << r1->describe();
  EXPECT_NE(r1->errors().find("truncated MCAP at byte offset"), std::string::npos) << r1->describe();
  EXPECT_NE(r1->errors().find("--recover"), std::string::npos) << r1->describe();
  EXPECT_EQ(r1->output().find("replayed"), std::string::npos) << "nothing may be published from a damaged file";

  // One flipped byte inside the first chunk's messages: the chunk CRC catches it.
  const mcap::Summary s = mcap::read_summary(good);
  ASSERT_FALSE(s.chunk_indexes.empty());
  const std::uint64_t at = s.chunk_indexes.front().chunk_start_offset + s.chunk_indexes.front().chunk_length / 2;
  std::vector<char> corrupt = bytes;
  corrupt[at] = static_cast<char>(corrupt[at] ^ 0x5a);
  const std::string damaged = dir_ + "/corrupt.mcap";
  std::ofstream(damaged, std::ios::binary).write(corrupt.data(), static_cast<std::streamsize>(corrupt.size()));
  auto r2 = start("curvetrack-replay", {damaged, "--fast"});
  EXPECT_EQ(r2->wait_for_exit(20s), std::optional<int>(2)) << r2->describe();
  EXPECT_NE(r2->errors().find("corrupt MCAP at byte offset " + std::to_string(s.chunk_indexes.front().chunk_start_offset)),
            std::string::npos)
      << r2->describe();
}

TEST_F(Tools, EchoOncePrintsThePublishedSampleFieldByField)
{
  using curvetrack_msgs::msg::VehicleState;
  auto probe = start("curvetrack-dds-probe", {"talk", "--types", "VehicleState", "--qos", "reliable", "--ns", "/echo",
                                              "--seed", "13", "--count", "1", "--wait-subscribers", "1",
                                              "--timeout-ms", "30000", "--stay"});
  auto echo = start("curvetrack-topic", {"echo", "/echo/VehicleState", "--once", "--timeout", "30"});
  ASSERT_EQ(echo->wait_for_exit(40s), std::optional<int>(0)) << echo->describe() << probe->describe();
  const VehicleState s = curvetrack::test::make_sample<VehicleState>(13);
  const std::string out = echo->output();
  const auto real = [](double d) { return curvetrack::cdr::format_real(d); };
  std::string expected_head = "header:\n  stamp:\n    sec: " + std::to_string(s.header().stamp().sec()) +
                              "\n    nanosec: " + std::to_string(s.header().stamp().nanosec()) + "\n  frame_id: '" +
                              s.header().frame_id() + "'\nx: " + real(s.x()) + "\ny: " + real(s.y()) + "\n";
  EXPECT_EQ(out.substr(0, expected_head.size()), expected_head) << out;
  EXPECT_NE(out.find("\ncovariance:\n- " + real(s.covariance()[0]) + "\n- " + real(s.covariance()[1]) + "\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("\n- " + real(s.covariance()[48]) + "\n"), std::string::npos) << out;
  EXPECT_EQ(out.substr(out.size() - 4), "---\n") << out;
  EXPECT_EQ(out.find("---"), out.size() - 4) << "exactly one message with --once";
}

TEST_F(Tools, ListAndInfoShowDiscoveredEndpoints)
{
  auto probe = start("curvetrack-dds-probe", {"talk", "--types", "Path", "--qos", "latched", "--ns", "/lst", "--stay"});
  ASSERT_TRUE(probe->wait_for_output("done", 20s)) << probe->describe();
  auto list = start("curvetrack-topic", {"list", "--spin-time", "6"});
  ASSERT_EQ(list->wait_for_exit(20s), std::optional<int>(0)) << list->describe();
  EXPECT_NE(list->output().find("/lst/Path [curvetrack_msgs/msg/Path] 1 publisher, 0 subscribers\n"), std::string::npos)
      << list->describe();
  auto info = start("curvetrack-topic", {"info", "/lst/Path"});
  ASSERT_EQ(info->wait_for_exit(20s), std::optional<int>(0)) << info->describe();
  const std::string out = info->output();
  EXPECT_NE(out.find("Type: curvetrack_msgs/msg/Path\nPublisher count: 1\nSubscription count: 0\n"), std::string::npos)
      << out;
  EXPECT_NE(out.find("Node name: /lst/talker\nEndpoint type: PUBLISHER\n"), std::string::npos) << out;
  EXPECT_NE(out.find("Topic type: curvetrack_msgs::msg::dds_::Path_\n"), std::string::npos) << "the DDS name\n" << out;
  EXPECT_NE(out.find("  Reliability: RELIABLE\n  Durability: TRANSIENT_LOCAL\n"), std::string::npos) << out;
  auto missing = start("curvetrack-topic", {"info", "/lst/Nothing", "--spin-time", "0.5"});
  EXPECT_EQ(missing->wait_for_exit(20s), std::optional<int>(1)) << missing->describe();
}

TEST_F(Tools, HzCountsOnlyNewSamplesNotTheHistoryOfADurableTopic)
{
  // Ten samples of a durable (transient_local, depth 10) topic, then silence: hz must not count
  // the history it is sent on matching (it reported ~60 Hz with min 0.000 s that way).
  auto probe = start("curvetrack-dds-probe", {"talk", "--types", "VehicleState", "--qos", "durable", "--ns", "/hzt",
                                              "--count", "10", "--stay"});
  ASSERT_TRUE(probe->wait_for_output("done", 20s)) << probe->describe();
  auto hz = start("curvetrack-topic", {"hz", "/hzt/VehicleState", "--timeout", "3"});
  ASSERT_EQ(hz->wait_for_exit(30s), std::optional<int>(1)) << hz->describe();
  EXPECT_NE(hz->errors().find("no message on /hzt/VehicleState within 3 s"), std::string::npos) << hz->describe();
  EXPECT_EQ(hz->output().find("average rate"), std::string::npos) << hz->describe();
  // echo still takes the history (as ros2 topic echo on a durable topic).
  auto echo = start("curvetrack-topic", {"echo", "/hzt/VehicleState", "--once", "--timeout", "10"});
  EXPECT_EQ(echo->wait_for_exit(30s), std::optional<int>(0)) << echo->describe();
}

TEST_F(Tools, InfoCountsAPublisherDiscoveredAfterTheSubscriber)
{
  // A subscriber from the start, its publisher 1.5 s later: info (which used to stop 0.5 s after
  // it first knew the topic) must count both, as list does.
  auto listener = start("curvetrack-dds-probe", {"listen", "--types", "Path", "--qos", "latched", "--ns", "/inf",
                                                 "--count", "1000", "--timeout-ms", "60000"});
  auto info = start("curvetrack-topic", {"info", "/inf/Path", "--spin-time", "8"});
  ChildProcess late(
      {"/bin/sh", "-c",
       "sleep 1.5; exec " + bin("curvetrack-dds-probe") + " talk --types Path --qos latched --ns /inf --stay"});
  ASSERT_EQ(info->wait_for_exit(30s), std::optional<int>(0)) << info->describe();
  EXPECT_NE(info->output().find("Publisher count: 1\nSubscription count: 1\n"), std::string::npos) << info->describe();
}

TEST_F(Tools, EveryToolAndSubcommandHasHelp)
{
  const std::vector<std::vector<std::string>> commands = {{"curvetrack-planner"},
                                                          {"curvetrack-sim"},
                                                          {"curvetrack-estimator"},
                                                          {"curvetrack-controller"},
                                                          {"curvetrack-learner"},
                                                          {"curvetrack-recorder"},
                                                          {"curvetrack-recorder", "--recover", "x.mcap"},
                                                          {"curvetrack-replay"},
                                                          {"curvetrack-report"},
                                                          {"curvetrack-mcap-info"},
                                                          {"curvetrack-topic"},
                                                          {"curvetrack-topic", "list"},
                                                          {"curvetrack-topic", "echo"},
                                                          {"curvetrack-topic", "hz"},
                                                          {"curvetrack-topic", "info"},
                                                          {"curvetrack-offline"},
                                                          {"curvetrack-offline", "episode"},
                                                          {"curvetrack-offline", "train"},
                                                          {"curvetrack-offline", "evaluate"},
                                                          {"curvetrack-launch"},
                                                          {"curvetrack-dds-probe"},
                                                          {"curvetrack-scripted-commander"}};
  for (const auto& command : commands) {
    std::vector<std::string> args(command.begin() + 1, command.end());
    args.push_back("--help");
    auto p = start(command.front(), args);
    const auto rc = p->wait_for_exit(20s);
    EXPECT_EQ(rc, std::optional<int>(0)) << p->describe();
    EXPECT_NE(p->output().find("usage"), std::string::npos) << p->describe();
  }
}

TEST_F(Tools, BadArgumentsExitWithCode2)
{
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"curvetrack-topic", {}},
      {"curvetrack-topic", {"frobnicate"}},
      {"curvetrack-topic", {"echo"}},
      {"curvetrack-topic", {"echo", "/bad//name"}},
      {"curvetrack-topic", {"echo", "/x", "--count", "zero"}},
      {"curvetrack-topic", {"hz", "/x", "--csv"}},
      {"curvetrack-topic", {"echo", "/x", "--type", "NoSuchType"}},
      {"curvetrack-topic", {"list", "--no-such-flag"}},
      {"curvetrack-recorder", {"--allow", "/a b"}},
      {"curvetrack-recorder", {"--namespaces", "/9bad"}},
      {"curvetrack-recorder", {"-p", "chunk_size:=1"}},
      {"curvetrack-recorder", {"--recover", dir_ + "/missing.mcap"}},
      {"curvetrack-recorder", {"-o", dir_ + "/no/such/dir/x.mcap"}},
      {"curvetrack-recorder", {"--schema-encoding", "ros2idl"}},
      {"curvetrack-recorder", {"-p", "schema_encoding:=msg"}},
      {"curvetrack-replay", {}},
      {"curvetrack-replay", {dir_ + "/missing.mcap"}},
      {"curvetrack-replay", {"x.mcap", "--rate", "-1"}},
      {"curvetrack-replay", {"x.mcap", "--rate", "fast"}},
      {"curvetrack-replay", {"x.mcap", "--rate", "2", "--fast"}},
  };
  for (const auto& [tool, args] : cases) {
    auto p = start(tool, args);
    EXPECT_EQ(p->wait_for_exit(20s), std::optional<int>(2)) << p->describe();
    EXPECT_NE(p->errors().find("error"), std::string::npos) << p->describe();
  }
  // A file that is not MCAP at all.
  const std::string junk = dir_ + "/junk.mcap";
  std::ofstream(junk) << "not an mcap file\n";
  auto p = start("curvetrack-replay", {junk});
  EXPECT_EQ(p->wait_for_exit(20s), std::optional<int>(2)) << p->describe();
  EXPECT_NE(p->errors().find("byte offset 0"), std::string::npos) << p->describe();
}
