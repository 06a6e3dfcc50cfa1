// curvetrack-topic's views without DDS: topic summaries and info from discovered endpoints, the
// hz statistics, the echo printer, and the command line.
#include <gtest/gtest.h>

#include <cmath>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "config/command_line.hpp"
#include "core/input_error.hpp"
#include "dds/message_pubsub_types.hpp"
#include "support/sample_messages.hpp"
#include "topic/topic_command.hpp"
#include "topic/topic_views.hpp"

namespace curvetrack::topic {
namespace {

dds::DiscoveredEndpoint endpoint(dds::DiscoveredEndpoint::Kind kind, const std::string& topic, const std::string& guid,
                                 const std::string& participant = "p1")
{
  dds::DiscoveredEndpoint e;
  e.kind = kind;
  e.topic = topic;
  e.dds_topic = topic.empty() ? "other" : "rt" + topic;
  e.guid = guid;
  e.participant = participant;
  e.node = "/uav1/estimator";
  e.type_name = "curvetrack_msgs::msg::dds_::VehicleState_";
  return e;
}

TEST(TopicViews, ListCountsPublishersAndSubscribersPerTopic)
{
  using K = dds::DiscoveredEndpoint::Kind;
  const std::vector<dds::DiscoveredEndpoint> es = {
      endpoint(K::kWriter, "/uav1/state", "a"), endpoint(K::kReader, "/uav1/state", "b"),
      endpoint(K::kReader, "/uav1/state", "c"), endpoint(K::kReader, "/uav1/state", "mine", "me"),
      endpoint(K::kWriter, "", "d"),  // not a ROS 2 topic
      endpoint(K::kWriter, "/clock", "e")};
  const auto topics = summarize(es, "me");
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(format_list(topics),
            "/clock [curvetrack_msgs/msg/VehicleState] 1 publisher, 0 subscribers\n"
            "/uav1/state [curvetrack_msgs/msg/VehicleState] 1 publisher, 2 subscribers\n")
      << "DDS type names shown as ROS 2 names";
  const std::string info = format_info("/uav1/state", es, "me");
  EXPECT_EQ(info.rfind("Type: curvetrack_msgs/msg/VehicleState\nPublisher count: 1\nSubscription count: 2\n", 0), 0u)
      << info;
  EXPECT_NE(info.find("Node name: /uav1/estimator\nEndpoint type: PUBLISHER\nGID: a\n"), std::string::npos) << info;
  EXPECT_EQ(info.find("GID: mine"), std::string::npos);
  EXPECT_EQ(format_info("/nothing", es), "");
}

TEST(TopicViews, RateMeterStatistics)
{
  RateMeter m(3);
  EXPECT_EQ(m.stats().periods, 0u);
  m.add(0.0);
  m.add(0.1);
  m.add(0.3);
  auto s = m.stats();
  EXPECT_EQ(s.periods, 2u);
  EXPECT_NEAR(s.rate, 1.0 / 0.15, 1e-9);
  EXPECT_NEAR(s.min, 0.1, 1e-12);
  EXPECT_NEAR(s.max, 0.2, 1e-12);
  EXPECT_NEAR(s.std_dev, 0.05, 1e-12);
  m.add(0.4);
  m.add(0.5);  // the window keeps the last 3 periods: 0.2, 0.1, 0.1
  s = m.stats();
  EXPECT_EQ(s.periods, 3u);
  EXPECT_NEAR(s.max, 0.2, 1e-12);
  EXPECT_NEAR(s.rate, 3.0 / 0.4, 1e-9);
  EXPECT_EQ(format_rate(s).rfind("average rate: 7.500\n\tmin: 0.100s max: 0.200s", 0), 0u) << format_rate(s);
  EXPECT_THROW(RateMeter(0), std::invalid_argument);
}

TEST(TopicViews, EchoPrinterYamlAndCsv)
{
  using curvetrack_msgs::msg::Clock;
  Clock c = test::make_sample<Clock>(1);
  curvetrack_msgs::msg::ClockPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(64);
  ASSERT_TRUE(type.serialize(&c, &payload));
  EchoPrinter yaml("curvetrack_msgs::msg::Clock", EchoPrinter::Format::kYaml);
  EXPECT_EQ(yaml.print(payload.data, payload.length), "clock:\n  sec: " + std::to_string(c.clock().sec()) +
                                                          "\n  nanosec: " + std::to_string(c.clock().nanosec()) + "\n---\n");
  EchoPrinter csv("curvetrack_msgs::msg::Clock", EchoPrinter::Format::kCsv);
  const std::string row = std::to_string(c.clock().sec()) + "," + std::to_string(c.clock().nanosec()) + "\n";
  EXPECT_EQ(csv.print(payload.data, payload.length), "clock.sec,clock.nanosec\n" + row);
  EXPECT_EQ(csv.print(payload.data, payload.length), row) << "the header comes once";
  EXPECT_THROW(EchoPrinter("Nope", EchoPrinter::Format::kYaml), std::invalid_argument);
  // The DDS name (as discovered) and the ROS 2 name (as typed) decode the same.
  for (const char* name : {"curvetrack_msgs::msg::dds_::Clock_", "curvetrack_msgs/msg/Clock"})
    EXPECT_EQ(EchoPrinter(name, EchoPrinter::Format::kCsv).print(payload.data, payload.length),
              "clock.sec,clock.nanosec\n" + row)
        << name;
}

TEST(TopicCommand, ParsesVerbsTopicsAndRefusesBadInput)
{
  const auto command = [](std::vector<std::string> argv, const std::string& ns = "/") {
    TopicFlags flags;
    const config::CommandLine cl = flags.command_line();
    config::parse(argv, topic_schema(), cl);
    return flags.command(ns);
  };
  EXPECT_EQ(command({"list"}).verb, TopicCommand::Verb::kList);
  const TopicCommand echo = command({"echo", "state", "--once"}, "/uav1");
  EXPECT_EQ(echo.verb, TopicCommand::Verb::kEcho);
  EXPECT_EQ(echo.topic, "/uav1/state");
  EXPECT_EQ(echo.count, 1u);
  EXPECT_EQ(command({"hz", "/clock", "--window", "50"}).window, 50u);
  EXPECT_EQ(command({"echo", "/a", "--timeout", "2.5"}).timeout, 2.5);
  // --type in any spelling; endpoints match by rmw's DDS name.
  for (const char* type :
       {"curvetrack_msgs/msg/Path", "curvetrack_msgs::msg::Path", "curvetrack_msgs::msg::dds_::Path_"})
    EXPECT_EQ(command({"echo", "/a", "--type", type}).type_name, "curvetrack_msgs::msg::dds_::Path_") << type;
  EXPECT_EQ(command({"echo", "/a", "--type", "Greeting"}).type_name, "Greeting") << "a foreign type as given";
  EXPECT_THROW(command({"frob"}), InputError);
  EXPECT_THROW(command({"echo"}), InputError);
  EXPECT_THROW(command({"list", "/a"}), InputError);
  EXPECT_EQ(command({"contract"}).verb, TopicCommand::Verb::kContract);
  EXPECT_THROW(command({"contract", "/a"}), InputError);
  EXPECT_THROW(command({"echo", "/a//b"}), InputError);
  EXPECT_THROW(command({"echo", "/a", "--count", "0"}), InputError);
  EXPECT_THROW(command({"echo", "/a", "--once", "--count", "3"}), InputError);
  EXPECT_THROW(command({"hz", "/a", "--csv"}), InputError);
  EXPECT_THROW(command({"echo", "/a", "--timeout", "-1"}), InputError);
  EXPECT_THROW(command({}), InputError);
}

}  // namespace
}  // namespace curvetrack::topic
