// The replay's plan without DDS: which channels, with which type and QoS; when each message is due.
#include <gtest/gtest.h>

#include <cmath>

#include "config/command_line.hpp"
#include "core/input_error.hpp"
#include "recorder/recording_writer.hpp"
#include "replay/replay_params.hpp"
#include "replay/replay_plan.hpp"

namespace curvetrack::replay {
namespace {

using namespace std::chrono_literals;

TEST(ReplaySchedule, KeepsRecordedSpacingScaledByRate)
{
  ReplaySchedule original(1.0);
  EXPECT_EQ(original.due(5'000'000'000), 0ns);
  EXPECT_EQ(original.due(5'020'000'000), 20ms);
  EXPECT_EQ(original.due(4'000'000'000), 0ns) << "earlier than the first: due at once";
  ReplaySchedule twice(2.0);
  twice.due(100);
  EXPECT_EQ(twice.due(100 + 1'000'000), 500us);
  ReplaySchedule fast(0.0);
  EXPECT_TRUE(fast.as_fast_as_possible());
  fast.due(1);
  EXPECT_EQ(fast.due(1'000'000'000'000), 0ns);
  EXPECT_THROW(ReplaySchedule(-1.0), std::invalid_argument);
  EXPECT_THROW(ReplaySchedule(std::nan("")), std::invalid_argument);
}

mcap::Summary summary_with(std::vector<mcap::Channel> channels)
{
  mcap::Summary s;
  s.schemas[1] = mcap::Schema{1, "curvetrack_msgs::msg::Imu", "omgidl", "..."};
  for (auto& c : channels) s.channels[c.id] = c;
  mcap::Statistics st;
  st.channel_message_counts[1] = 7;
  s.statistics = st;
  return s;
}

TEST(ReplayPlan, ChannelsCarryTypeAndRecordedQosAndPassTheFilter)
{
  const auto s = summary_with({
      {1, 1, "/uav1/sensors/imu", "cdr", recorder::channel_metadata("rt/uav1/sensors/imu", "x", dds::QosPreset::sensor())},
      {2, 0, "/uav1/mission/path", "cdr",
       recorder::channel_metadata("rt/uav1/mission/path", "curvetrack_msgs::msg::Path", dds::QosPreset::latched())},
      {3, 1, "/uav2/sensors/imu", "cdr", {}},
  });
  const auto all = plan_channels(s, recorder::TopicFilter({}, {}, {"/uav2/*"}));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].type_name, "curvetrack_msgs::msg::dds_::Imu_") << "the schema name wins, in rmw's DDS spelling";
  EXPECT_EQ(all[0].qos, dds::QosPreset::sensor());
  EXPECT_EQ(all[0].message_count, 7u);
  EXPECT_EQ(all[1].type_name, "curvetrack_msgs::msg::dds_::Path_")
      << "no schema: the dds_type metadata (here a recording's from before rmw's names)";
  EXPECT_EQ(all[1].qos, dds::QosPreset::latched());
  EXPECT_EQ(plan_channels(s, recorder::TopicFilter({"/uav2"}, {}, {})).size(), 1u);

  EXPECT_THROW(plan_channels(summary_with({{1, 0, "/a", "cdr", {}}}), {}), std::invalid_argument) << "no type";
  EXPECT_THROW(plan_channels(summary_with({{1, 1, "relative", "cdr", {}}}), {}), std::invalid_argument);
  EXPECT_THROW(plan_channels(summary_with({{1, 1, "/a", "json", {}}}), {}), std::invalid_argument);
  EXPECT_THROW(plan_channels(summary_with({{1, 1, "/a", "cdr", {{"durability", "forever"}}}}), {}),
               std::invalid_argument);
}

TEST(ReplayPlan, Ros2msgSchemasNameTheTypeByItsRos2Name)
{
  // As `curvetrack-recorder --schema-encoding ros2msg` writes them: the ROS 2 name, rosbag2's QoS
  // list next to curvetrack's own QoS keys (which replay reads).
  mcap::Summary s;
  s.schemas[1] = mcap::Schema{1, "curvetrack_msgs/msg/Path", "ros2msg", "..."};
  auto metadata = recorder::channel_metadata("rt/uav1/mission/path", "curvetrack_msgs::msg::dds_::Path_",
                                             dds::QosPreset::latched());
  metadata["offered_qos_profiles"] = recorder::offered_qos_profiles({dds::QosPreset::latched()});
  s.channels[1] = mcap::Channel{1, 1, "/uav1/mission/path", "cdr", metadata};
  const auto plan = plan_channels(s, recorder::TopicFilter({}, {}, {}));
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].type_name, "curvetrack_msgs::msg::dds_::Path_");
  EXPECT_EQ(plan[0].qos, dds::QosPreset::latched());
}

TEST(ReplayParams, FlagsAndTheirErrors)
{
  const auto parsed = [](std::vector<std::string> argv) {
    ReplayFlags flags;
    const config::Parameters args = config::parse(argv, ReplayParams::schema(), flags.command_line());
    ReplayParams p = ReplayParams::from(args.values);
    flags.apply(p);
    return p;
  };
  EXPECT_EQ(parsed({"f.mcap"}).rate, 1.0);
  EXPECT_EQ(parsed({"f.mcap", "--rate", "2.5"}).rate, 2.5);
  EXPECT_EQ(parsed({"f.mcap", "--fast"}).rate, 0.0);
  EXPECT_EQ(parsed({"f.mcap", "--wait-subscribers", "2"}).wait_subscribers, 2);
  EXPECT_EQ(parsed({"f.mcap", "--allow", "/a/*,/b"}).topics.allow, (std::vector<std::string>{"/a/*", "/b"}));
  EXPECT_EQ(parsed({"f.mcap"}).file, "f.mcap");
  EXPECT_THROW(parsed({}), InputError);
  EXPECT_THROW(parsed({"a.mcap", "b.mcap"}), InputError);
  EXPECT_THROW(parsed({"f.mcap", "--rate", "-1"}), InputError);
  EXPECT_THROW(parsed({"f.mcap", "--rate", "x"}), InputError);
  EXPECT_THROW(parsed({"f.mcap", "--rate", "2", "--fast"}), InputError);
  EXPECT_THROW(parsed({"f.mcap", "--wait-subscribers", "-3"}), InputError);
  EXPECT_THROW(parsed({"f.mcap", "--deny", "/a b"}), InputError);
  // A bad filter entry names its own key or flag, not always `allow`.
  const auto key_of = [&](std::vector<std::string> argv) {
    try {
      parsed(std::move(argv));
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of({"f.mcap", "--deny", "/a b"}), "--deny");
  EXPECT_EQ(key_of({"f.mcap", "--namespaces", "/9x"}), "--namespaces");
  EXPECT_EQ(key_of({"f.mcap", "-p", "deny:=[\"/a b\"]"}), "deny");
  EXPECT_EQ(key_of({"f.mcap", "-p", "namespaces:=[/9x]"}), "namespaces");
}

}  // namespace
}  // namespace curvetrack::replay
