// The recorder's logic without DDS: topic filters, QoS metadata both ways, and the recording
// writer's file (schemas in either encoding, channels, counts, what is on disk before close).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>

#include "config/command_line.hpp"
#include "curvetrack_msgs/msg_text.hpp"
#include "mcap/indexed_reader.hpp"
#include "mcap/stream_reader.hpp"
#include "recorder/recorder_node.hpp"
#include "recorder/recorder_params.hpp"
#include "recorder/recording_writer.hpp"
#include "recorder/topic_filter.hpp"
#include "support/process.hpp"

namespace curvetrack::recorder {
namespace {

// The depth noted in a channel's metadata: the contract's for its topics (by name and type, in
// any namespace), else the depth of the preset the writer's QoS looks like.
TEST(ContractDepth, FromTheTopicContractElseByTheWritersQos)
{
  const dds::QosPreset volatile_reliable = dds::QosPreset::reliable(0);
  const dds::QosPreset durable = dds::QosPreset::reliable_durable(0);
  EXPECT_EQ(contract_depth("/uav1/state", "curvetrack_msgs::msg::dds_::VehicleState_", durable), 10);
  EXPECT_EQ(contract_depth("/uav1/control/command", "curvetrack_msgs::msg::dds_::ControlCommand_", durable), 10);
  EXPECT_EQ(contract_depth("/uav2/sensors/imu", "curvetrack_msgs::msg::dds_::Imu_", volatile_reliable), 5);
  EXPECT_EQ(contract_depth("/uav1/sim/truth", "curvetrack_msgs::msg::dds_::SimTruth_", volatile_reliable), 5);
  EXPECT_EQ(contract_depth("/uav1/control/tracking", "curvetrack_msgs::msg::dds_::TrackingStatus_", volatile_reliable),
            5);
  EXPECT_EQ(contract_depth("/uav1/learning/samples", "curvetrack_msgs::msg::dds_::IrlSample_", volatile_reliable),
            1000);
  EXPECT_EQ(contract_depth("/uav1/mission/path", "curvetrack_msgs::msg::dds_::Path_", durable), 1);
  EXPECT_EQ(contract_depth("/clock", "curvetrack_msgs::msg::dds_::Clock_", durable), 1);
  EXPECT_EQ(contract_depth("/learner/status", "curvetrack_msgs::msg::dds_::LearnerStatus_", volatile_reliable), 10);
  // Not in the contract: by the writer's QoS.
  const std::string foreign = "std_msgs::msg::dds_::String_";
  EXPECT_EQ(contract_depth("/chatter", foreign, durable), 1);
  EXPECT_EQ(contract_depth("/chatter", foreign, dds::QosPreset::sensor()), 5);
  EXPECT_EQ(contract_depth("/chatter", foreign, volatile_reliable), 10);
  // A name of the contract with another type is not the contract's topic.
  EXPECT_EQ(contract_depth("/uav1/learning/samples", foreign, volatile_reliable), 10);
  EXPECT_EQ(contract_depth("/uav1/my/sensors/baro", "curvetrack_msgs::msg::dds_::Airspeed_", volatile_reliable), 10);
}

TEST(TopicFilter, Wildcards)
{
  EXPECT_TRUE(wildcard_match("/uav*/sensors/*", "/uav12/sensors/imu"));
  EXPECT_FALSE(wildcard_match("/uav*/sensors/*", "/uav1/state"));
  EXPECT_TRUE(wildcard_match("*/diagnostics", "/uav1/diagnostics"));
  EXPECT_TRUE(wildcard_match("/uav?/state", "/uav3/state"));
  EXPECT_FALSE(wildcard_match("/uav?/state", "/uav33/state"));
  EXPECT_TRUE(wildcard_match("*", ""));
  EXPECT_FALSE(wildcard_match("/a", "/ab"));
  EXPECT_TRUE(wildcard_match("*a*b*c", "xxaxxbxxbc"));
}

TEST(TopicFilter, NamespacesAllowDeny)
{
  const TopicFilter all;
  EXPECT_TRUE(all.accepts("/clock"));
  const TopicFilter f({"/uav1", "/"}, {}, {"*/sensors/*"});
  EXPECT_TRUE(f.accepts("/uav1/state"));
  EXPECT_TRUE(f.accepts("/clock"));
  EXPECT_FALSE(f.accepts("/uav2/state"));
  EXPECT_FALSE(f.accepts("/uav10/state")) << "a namespace is a whole path segment";
  EXPECT_FALSE(f.accepts("/learner/status"));
  EXPECT_FALSE(f.accepts("/uav1/sensors/imu")) << "deny wins";
  const TopicFilter allow({}, {"/uav*/state", "/clock"}, {"/uav2/*"});
  EXPECT_TRUE(allow.accepts("/uav1/state"));
  EXPECT_FALSE(allow.accepts("/uav2/state"));
  EXPECT_FALSE(allow.accepts("/uav1/control/command"));
  const auto bad_list = [](std::vector<std::string> ns, std::vector<std::string> allow, std::vector<std::string> deny) {
    try {
      TopicFilter(std::move(ns), std::move(allow), std::move(deny));
    } catch (const TopicFilterError& e) {
      return e.list();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(bad_list({"/9x"}, {}, {}), "namespaces");
  EXPECT_EQ(bad_list({}, {"/a b"}, {}), "allow");
  EXPECT_EQ(bad_list({}, {"/ok"}, {""}), "deny");
  EXPECT_EQ(split_list(" /a, /b ,,/c"), (std::vector<std::string>{"/a", "/b", "/c"}));
}

TEST(RecordingWriter, QosMetadataRoundTrips)
{
  for (const dds::QosPreset q : {dds::QosPreset::sensor(), dds::QosPreset::latched(), dds::QosPreset::samples()}) {
    const auto meta = channel_metadata("rt/a/b", "T", q);
    EXPECT_EQ(qos_from_metadata(meta), q) << q.describe();
  }
  EXPECT_EQ(qos_from_metadata({}), dds::QosPreset::reliable(10));
  EXPECT_THROW(qos_from_metadata({{"reliability", "sometimes"}}), std::invalid_argument);
  EXPECT_THROW(qos_from_metadata({{"depth", "0"}}), std::invalid_argument);
  EXPECT_THROW(qos_from_metadata({{"depth", "ten"}}), std::invalid_argument);
}

TEST(RecordingWriter, WritesSchemasChannelsAndCountsAndFlushesByAge)
{
  const std::string dir = test::make_temp_dir("curvetrack-recorder");
  const std::string file = dir + "/r.mcap";
  {
    RecordingWriter w(file, mcap::WriterOptions{});
    // Types as discovery reports them: rmw's DDS names.
    const auto path = w.add_topic("/uav1/mission/path", "rt/uav1/mission/path", "curvetrack_msgs::msg::dds_::Path_",
                                  dds::QosPreset::latched());
    const auto imu = w.add_topic("/uav1/sensors/imu", "rt/uav1/sensors/imu", "curvetrack_msgs::msg::dds_::Imu_",
                                 dds::QosPreset::sensor());
    EXPECT_EQ(w.add_topic("/uav1/mission/path", "rt/uav1/mission/path", "curvetrack_msgs::msg::dds_::Path_",
                          dds::QosPreset::latched()),
              path);
    EXPECT_THROW(w.add_topic("/x", "rt/x", "curvetrack_msgs::msg::dds_::NoSuchType_", dds::QosPreset::sensor()),
                 std::invalid_argument);
    EXPECT_THROW(w.add_topic("/x", "rt/x", "other_msgs::msg::dds_::Path_", dds::QosPreset::sensor()),
                 std::invalid_argument)
        << "a Path of another package is not ours";
    const std::uint8_t payload[8] = {0, 1, 0, 0, 1, 2, 3, 4};
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(w.write(imu, payload, sizeof payload, 1000 + k, 900 + k));
    EXPECT_TRUE(w.write(path, payload, sizeof payload, 2000, 1500));
    EXPECT_TRUE(w.write(path, payload, sizeof payload, 1990, 1501));  // delivered later, received earlier
    EXPECT_EQ(w.durable(), 0u) << "the open chunk is not on disk yet";
    EXPECT_FALSE(w.flush_older_than(0, 1));
    EXPECT_TRUE(w.flush_older_than(~0ull / 2, 1));
    EXPECT_EQ(w.durable(), 7u);
    // A streaming reader sees the flushed messages before close (as after a SIGKILL).
    mcap::StreamReader r(file);
    mcap::Message m;
    int n = 0;
    try {
      while (r.next(m)) ++n;
    } catch (const mcap::FormatError&) {
    }
    EXPECT_EQ(n, 7);
    const auto counts = w.counts();
    ASSERT_EQ(counts.size(), 2u);
    EXPECT_EQ(counts[1].topic, "/uav1/sensors/imu");
    EXPECT_EQ(counts[1].received, 5u);
    EXPECT_EQ(counts[1].written, 5u);
    w.close();
  }
  mcap::IndexedReader reader(file);
  const auto& s = reader.summary();
  ASSERT_EQ(s.channels.size(), 2u);
  const auto& path_channel = s.channels.at(1);
  EXPECT_EQ(path_channel.topic, "/uav1/mission/path");
  EXPECT_EQ(path_channel.message_encoding, "cdr");
  EXPECT_EQ(path_channel.metadata.at("durability"), "transient_local");
  EXPECT_EQ(path_channel.metadata.at("depth"), "1");
  EXPECT_EQ(path_channel.metadata.at("dds_type"), "curvetrack_msgs::msg::dds_::Path_");
  EXPECT_EQ(s.schemas.at(path_channel.schema_id).name, "curvetrack_msgs::msg::Path") << "omgidl: the IDL struct";
  EXPECT_EQ(s.schemas.at(path_channel.schema_id).encoding, "omgidl");
  EXPECT_NE(s.schemas.at(path_channel.schema_id).data.find("struct PathSample"), std::string::npos);
  EXPECT_EQ(s.statistics->message_count, 7u);
  std::vector<std::uint64_t> path_times;
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& c) {
    if (c.topic == "/uav1/mission/path") path_times.push_back(m.log_time);
  });
  EXPECT_EQ(path_times, (std::vector<std::uint64_t>{2000, 2000})) << "log times follow delivery order per topic";
  std::filesystem::remove_all(dir);
}

TEST(RecordingWriter, Ros2MsgSchemasCarryTheMsgTextAndRosbag2sQos)
{
  const std::string dir = test::make_temp_dir("curvetrack-recorder");
  const std::string file = dir + "/r.mcap";
  // Two writers of the path, one of them volatile (the channel records what the reader matched).
  dds::QosPreset volatile_path = dds::QosPreset::latched();
  volatile_path.durability = dds::QosPreset::Durability::kVolatile;
  {
    RecordingWriter w(file, mcap::WriterOptions{}, SchemaEncoding::kRos2Msg);
    EXPECT_EQ(w.schema_encoding(), SchemaEncoding::kRos2Msg);
    w.add_topic("/uav1/mission/path", "rt/uav1/mission/path", "curvetrack_msgs::msg::dds_::Path_", volatile_path,
                {dds::QosPreset::latched(), volatile_path});
    w.add_topic("/uav1/sensors/imu", "rt/uav1/sensors/imu", "curvetrack_msgs::msg::dds_::Imu_",
                dds::QosPreset::sensor());
    EXPECT_THROW(w.add_topic("/x", "rt/x", "curvetrack_msgs::msg::dds_::NoSuchType_", dds::QosPreset::sensor()),
                 std::invalid_argument);
    w.close();
  }
  mcap::IndexedReader reader(file);
  const auto& s = reader.summary();
  EXPECT_EQ(s.header.profile, "ros2") << "the registry's ros2 profile: cdr, ros2msg, offered_qos_profiles";
  ASSERT_EQ(s.channels.size(), 2u);
  const auto& path = s.channels.at(1);
  const auto& schema = s.schemas.at(path.schema_id);
  EXPECT_EQ(schema.name, "curvetrack_msgs/msg/Path") << "ros2msg: the ROS 2 interface, as rosbag2 names it";
  EXPECT_EQ(schema.encoding, "ros2msg");
  EXPECT_EQ(schema.data, curvetrack_msgs::ros2msg_schema("curvetrack_msgs/msg/Path"));
  EXPECT_EQ(path.message_encoding, "cdr");
  EXPECT_EQ(path.metadata.at("dds_type"), "curvetrack_msgs::msg::dds_::Path_");
  EXPECT_EQ(qos_from_metadata(path.metadata), volatile_path) << "curvetrack's own keys stay, for replay";

  const YAML::Node offered = YAML::Load(path.metadata.at("offered_qos_profiles"));
  ASSERT_TRUE(offered.IsSequence());
  ASSERT_EQ(offered.size(), 2u) << "one profile per writer";
  std::vector<std::string> keys;
  for (const auto& kv : offered[0]) keys.push_back(kv.first.as<std::string>());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"history", "depth", "reliability", "durability", "deadline", "lifespan",
                                      "liveliness", "liveliness_lease_duration", "avoid_ros_namespace_conventions"}));
  // rmw's values: keep_last 1, reliable 1, transient_local 1 / volatile 2, automatic 1.
  EXPECT_EQ(offered[0]["history"].as<int>(), 1);
  EXPECT_EQ(offered[0]["depth"].as<int>(), 1);
  EXPECT_EQ(offered[0]["reliability"].as<int>(), 1);
  EXPECT_EQ(offered[0]["durability"].as<int>(), 1);
  EXPECT_EQ(offered[1]["durability"].as<int>(), 2);
  EXPECT_EQ(offered[0]["liveliness"].as<int>(), 1);
  for (const char* duration : {"deadline", "lifespan", "liveliness_lease_duration"}) {
    EXPECT_EQ(offered[0][duration]["sec"].as<std::uint64_t>(), 9223372036u) << duration << ": rmw's infinity";
    EXPECT_EQ(offered[0][duration]["nsec"].as<std::uint64_t>(), 854775807u) << duration;
  }
  EXPECT_FALSE(offered[0]["avoid_ros_namespace_conventions"].as<bool>());

  const YAML::Node imu = YAML::Load(s.channels.at(2).metadata.at("offered_qos_profiles"));
  ASSERT_EQ(imu.size(), 1u) << "no writers given: the channel's QoS";
  EXPECT_EQ(imu[0]["reliability"].as<int>(), 2) << "best effort";
  EXPECT_EQ(imu[0]["durability"].as<int>(), 2) << "volatile";
  EXPECT_EQ(imu[0]["depth"].as<int>(), 5);
  std::filesystem::remove_all(dir);
}

TEST(RecordingWriter, OmgIdlIsTheDefaultWithoutRosbag2Metadata)
{
  const std::string dir = test::make_temp_dir("curvetrack-recorder");
  const std::string file = dir + "/r.mcap";
  {
    RecordingWriter w(file, mcap::WriterOptions{});
    EXPECT_EQ(w.schema_encoding(), SchemaEncoding::kOmgIdl);
    w.add_topic("/uav1/state", "rt/uav1/state", "curvetrack_msgs::msg::dds_::VehicleState_",
                dds::QosPreset::reliable());
    w.close();
  }
  mcap::IndexedReader reader(file);
  const auto& s = reader.summary();
  EXPECT_EQ(s.header.profile, "");
  EXPECT_EQ(s.schemas.at(s.channels.at(1).schema_id).encoding, "omgidl");
  EXPECT_EQ(s.channels.at(1).metadata.count("offered_qos_profiles"), 0u);
  std::filesystem::remove_all(dir);
}

TEST(RecordingWriter, OfferedQosProfilesOfKeepAllAndSchemaEncodingNames)
{
  dds::QosPreset keep_all = dds::QosPreset::stream_writer();
  const YAML::Node p = YAML::Load(offered_qos_profiles({keep_all}));
  EXPECT_EQ(p[0]["history"].as<int>(), 2) << "keep_all";
  EXPECT_EQ(p[0]["depth"].as<int>(), dds::QosPreset::kSimStreamBound);
  EXPECT_EQ(YAML::Load(offered_qos_profiles({})).size(), 0u);
  EXPECT_EQ(parse_schema_encoding("omgidl"), SchemaEncoding::kOmgIdl);
  EXPECT_EQ(parse_schema_encoding("ros2msg"), SchemaEncoding::kRos2Msg);
  EXPECT_STREQ(schema_encoding_name(SchemaEncoding::kRos2Msg), "ros2msg");
  EXPECT_THROW(parse_schema_encoding("ros2idl"), std::invalid_argument);
  EXPECT_THROW(parse_schema_encoding(""), std::invalid_argument);
}

TEST(RecorderParams, SchemaEncodingFromFlagOrParameterAndBadValuesNameTheOption)
{
  RecorderFlags flags;
  const config::CommandLine cl = flags.command_line();
  RecorderParams p =
      RecorderParams::from(config::parse({"--schema-encoding", "ros2msg"}, RecorderParams::schema(), cl).values);
  EXPECT_EQ(p.schema_encoding, "omgidl") << "the default, until the flag applies";
  flags.apply(p);
  EXPECT_EQ(p.schema_encoding, "ros2msg");
  EXPECT_EQ(RecorderParams::from(config::parse({"-p", "schema_encoding:=ros2msg"}, RecorderParams::schema(), cl).values)
                .schema_encoding,
            "ros2msg");
  RecorderFlags bad;
  config::parse({"--schema-encoding", "ros2"}, RecorderParams::schema(), bad.command_line());
  try {
    bad.apply(p);
    ADD_FAILURE() << "--schema-encoding ros2 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--schema-encoding");
    EXPECT_NE(std::string(e.what()).find("neither omgidl nor ros2msg"), std::string::npos) << e.what();
  }
  try {
    config::parse({"-p", "schema_encoding:=idl"}, RecorderParams::schema(), cl);
    ADD_FAILURE() << "schema_encoding:=idl accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "schema_encoding");
  }
}

TEST(RecorderParams, FlagsOverrideAndBadListsAreInputErrors)
{
  RecorderFlags flags;
  const config::CommandLine cl = flags.command_line();
  const config::Parameters args =
      config::parse({"-o", "x.mcap", "--deny", "*/imu,*/gnss", "-p", "chunk_size:=8192"}, RecorderParams::schema(), cl);
  RecorderParams p = RecorderParams::from(args.values);
  flags.apply(p);
  EXPECT_EQ(p.output, "x.mcap");
  EXPECT_EQ(p.topics.deny, (std::vector<std::string>{"*/imu", "*/gnss"}));
  EXPECT_EQ(p.chunk_size, 8192);
  RecorderFlags bad;
  config::parse({"--namespaces", "/ok,/9bad"}, RecorderParams::schema(), bad.command_line());
  const auto key_of = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of([&] { bad.apply(p); }), "--namespaces");
  EXPECT_THROW(config::parse({"-p", "chunk_size:=10"}, RecorderParams::schema(), cl), InputError);
  EXPECT_EQ(key_of([&] { RecorderParams::from(config::parse({"-p", "allow:=[\"/a b\"]"}, RecorderParams::schema(), cl).values); }),
            "allow");
  EXPECT_EQ(key_of([&] { RecorderParams::from(config::parse({"-p", "deny:=[\"\"]"}, RecorderParams::schema(), cl).values); }),
            "deny");
}

}  // namespace
}  // namespace curvetrack::recorder
