// Node construction and in-process publish/subscribe (the cross-process cases are in
// tests/integration/).
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/input_error.hpp"
#include "dds/graph.hpp"
#include "dds/node.hpp"
#include "support/process.hpp"

using curvetrack::InputError;
using curvetrack::dds::Node;
using curvetrack::dds::NodeOptions;
using curvetrack::dds::QosPreset;
using namespace std::chrono_literals;

namespace {
NodeOptions options(const std::string& name, const std::string& ns)
{
  NodeOptions o;
  o.name = name;
  o.ns = ns;
  o.domain_id = curvetrack::test::test_domain_id();  // this process's own domain (flock), as the integration tests
  return o;
}
}  // namespace

TEST(Node, ResolvesRelativeAndAbsoluteTopicNames)
{
  Node node(options("controller", "/uav1"));
  EXPECT_EQ(node.fully_qualified_name(), "/uav1/controller");
  EXPECT_EQ(node.resolve_topic_name("state"), "/uav1/state");
  EXPECT_EQ(node.resolve_topic_name("control/command"), "/uav1/control/command");
  EXPECT_EQ(node.resolve_topic_name("/clock"), "/clock");
}

TEST(Node, BadNamesAreInputErrors)
{
  EXPECT_THROW(Node(options("1controller", "/uav1")), InputError);
  EXPECT_THROW(Node(options("controller", "/uav1//x")), InputError);
  Node node(options("controller", "/uav1"));
  EXPECT_THROW(node.resolve_topic_name("bad name"), InputError);
  EXPECT_THROW(node.create_publisher<curvetrack_msgs::msg::Clock>("state/", QosPreset::reliable()), InputError);
}

TEST(Node, BadDomainIsAnInputError)
{
  NodeOptions o = options("x", "/");
  o.domain_id = 500;
  EXPECT_THROW(Node{o}, InputError);
}

TEST(Node, SameTopicWithAnotherTypeIsRefused)
{
  Node node(options("n", "/t"));
  auto a = node.create_publisher<curvetrack_msgs::msg::Clock>("topic", QosPreset::reliable());
  EXPECT_THROW(node.create_publisher<curvetrack_msgs::msg::Path>("topic", QosPreset::reliable()), std::runtime_error);
}

TEST(Node, PublishesToItsOwnSubscriptionInBothStyles)
{
  Node node(options("self", "/loop"));
  std::mutex m;
  std::condition_variable cv;
  int got = 0;
  auto cb_sub = node.create_subscription<curvetrack_msgs::msg::Clock>(
      "clock_test", QosPreset::reliable(), [&](const curvetrack_msgs::msg::Clock& msg, const curvetrack::dds::MessageInfo&) {
        std::lock_guard<std::mutex> lock(m);
        got = msg.clock().sec();
        cv.notify_all();
      });
  auto take_sub = node.create_subscription<curvetrack_msgs::msg::Clock>("clock_test", QosPreset::reliable());
  auto pub = node.create_publisher<curvetrack_msgs::msg::Clock>("clock_test", QosPreset::reliable());
  ASSERT_TRUE(pub->wait_for_subscribers(2, 5s));
  ASSERT_TRUE(take_sub->wait_for_publishers(1, 5s));
  curvetrack_msgs::msg::Clock c;
  c.clock().sec(42);
  ASSERT_TRUE(pub->publish(c));
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return got == 42; }));
  }
  ASSERT_TRUE(take_sub->wait_for_message(5s));
  curvetrack_msgs::msg::Clock out;
  curvetrack::dds::MessageInfo info;
  ASSERT_TRUE(take_sub->take(out, &info));
  EXPECT_EQ(out.clock().sec(), 42);
  EXPECT_GT(info.reception_timestamp_ns, 0);
  EXPECT_FALSE(take_sub->take(out));
  EXPECT_EQ(pub->published_count(), 1u);
}

// A writer knows which participants its readers belong to (Graph's ids): the sim waits on this
// for the recorder's match, which discovery alone does not promise.
TEST(Node, AnEndpointTellsWhichParticipantsItIsMatchedWith)
{
  Node writer_node(options("writer", "/loop"));
  auto pub = writer_node.create_publisher<curvetrack_msgs::msg::Clock>("matched_test", QosPreset::reliable());
  Node stranger(options("stranger", "/loop"));
  const std::string reader_id = [&] {
    Node reader_node(options("reader", "/loop"));
    auto sub = reader_node.create_subscription<curvetrack_msgs::msg::Clock>("matched_test", QosPreset::reliable());
    EXPECT_TRUE(pub->wait_for_subscribers(1, 5s));
    EXPECT_TRUE(sub->wait_for_publishers(1, 5s));
    std::string id = curvetrack::dds::Graph::participant_id(reader_node);
    EXPECT_TRUE(pub->status().matched_with(id));
    EXPECT_TRUE(sub->status().matched_with(curvetrack::dds::Graph::participant_id(writer_node)));
    EXPECT_FALSE(pub->status().matched_with(curvetrack::dds::Graph::participant_id(stranger)));  // no reader there
    return id;
  }();
  // The reader's participant is gone: so is the match.
  for (auto until = std::chrono::steady_clock::now() + 5s;
       pub->status().matched_with(reader_id) && std::chrono::steady_clock::now() < until;)
    std::this_thread::sleep_for(10ms);
  EXPECT_FALSE(pub->status().matched_with(reader_id));
  EXPECT_EQ(pub->matched_count(), 0u);
}

TEST(Node, ASampleArrivingWhileItsSubscriptionIsBeingCreatedIsDelivered)
{
  // Fast DDS may call the listener before create_subscription() has returned (a matched writer's
  // samples arrive on another thread during the reader's enable(), the Subscription constructor's
  // last step). The subscription must take them then, and not run on a half-built or
  // half-destroyed object (the ASan build's UBSan checks that). A writer publishing without pause
  // while subscriptions come and go makes that window likely; each one must see samples.
  Node writer_node(options("writer", "/race"));
  Node reader_node(options("reader", "/race"));
  auto pub = writer_node.create_publisher<curvetrack_msgs::msg::Clock>("ticks", QosPreset::reliable_durable(10));
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    curvetrack_msgs::msg::Clock c;
    for (int i = 0; !stop; ++i) {
      c.clock().sec(i);
      pub->publish(c);
      std::this_thread::sleep_for(20us);
    }
  });
  int subscriptions_that_got_samples = 0;
  constexpr int kSubscriptions = 60;
  for (int k = 0; k < kSubscriptions; ++k) {
    std::atomic<int> got{0};
    auto sub = reader_node.create_subscription<curvetrack_msgs::msg::Clock>(
        "ticks", QosPreset::reliable_durable(10),
        [&](const curvetrack_msgs::msg::Clock&, const curvetrack::dds::MessageInfo&) { ++got; });
    for (int i = 0; i < 200 && got.load() == 0; ++i) std::this_thread::sleep_for(10ms);
    if (got.load() > 0) ++subscriptions_that_got_samples;
  }
  stop = true;
  writer.join();
  EXPECT_EQ(subscriptions_that_got_samples, kSubscriptions);
}

TEST(Node, ACallbackThatThrowsLosesItsSampleOnlyAndIsCountedPerTopic)
{
  // The guard of every subscription callback: an exception (e.g. a malformed stamp) must never
  // reach Fast DDS' thread, which would end the process. The sample is dropped and counted on its
  // topic; the next one is delivered.
  Node node(options("guard", "/guard"));
  std::mutex m;
  std::condition_variable cv;
  std::vector<int> delivered;
  auto sub = node.create_subscription<curvetrack_msgs::msg::Clock>(
      "ticks", QosPreset::reliable(10),
      [&](const curvetrack_msgs::msg::Clock& msg, const curvetrack::dds::MessageInfo&) {
        if (msg.clock().sec() == 1) throw std::invalid_argument("Time.nanosec 2000000000 is not below 1e9");
        if (msg.clock().sec() == 2) throw 42;  // not even a std::exception
        std::lock_guard<std::mutex> lock(m);
        delivered.push_back(msg.clock().sec());
        cv.notify_all();
      });
  auto pub = node.create_publisher<curvetrack_msgs::msg::Clock>("ticks", QosPreset::reliable(10));
  ASSERT_TRUE(pub->wait_for_subscribers(1, 5s));
  curvetrack_msgs::msg::Clock c;
  for (int sec : {1, 2, 3}) {
    c.clock().sec(sec);
    ASSERT_TRUE(pub->publish(c));
  }
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return !delivered.empty(); }));
  }
  EXPECT_EQ(delivered, std::vector<int>{3});
  EXPECT_EQ(sub->received_count(), 3u);
  EXPECT_EQ(sub->rejected_count(), 2u);
  EXPECT_EQ(node.rejections()->count("/guard/ticks"), 2u);
  EXPECT_EQ(node.rejections()->total(), 2u);
}

TEST(Node, AServicesOwnRejectionIsCountedUnderTheResolvedTopic)
{
  Node node(options("checker", "/uav7"));
  node.reject_sample("state", "header.stamp", "nanosec 2000000000 is not below 1e9");
  node.reject_sample("/clock", "clock", "sec -1 is before the epoch");
  node.reject_sample("state", "header.stamp", "again");
  EXPECT_EQ(node.rejections()->count("/uav7/state"), 2u);
  EXPECT_EQ(node.rejections()->count("/clock"), 1u);
  EXPECT_EQ(node.rejections()->total(), 3u);
  EXPECT_EQ(node.rejections()->by_topic().size(), 2u);
}

// The profile a node loads is the one its participant runs with. Fast DDS 2.9 reads the factory's
// default participant QoS once (load_profiles()); a profile loaded after that used to be ignored,
// and every participant ran on Fast DDS' built-in transports (shared memory plus UDP on every
// interface, multicast discovery, a 20 s lease) whatever profile was asked for. One profile per
// process: ctest runs each case in a process of its own.
namespace {
bool loaded_elsewhere(const Node& node, const std::string& wanted) { return node.profile() != wanted; }
}  // namespace

TEST(Profile, TheBuiltInLocalhostProfileIsWhatTheParticipantRuns)
{
  Node node(options("profile", "/"));
  if (loaded_elsewhere(node, "builtin:localhost")) GTEST_SKIP() << "this process loaded " << node.profile() << " first";
  const auto qos = node.participant()->get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  EXPECT_EQ(qos.transport().user_transports.size(), 2u);  // shared memory + UDP on 127.0.0.1
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.leaseDuration.seconds, 5);
  ASSERT_FALSE(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.empty());
  EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(
                *qos.wire_protocol().builtin.metatrafficUnicastLocatorList.begin()),
            "127.0.0.1");
}

TEST(Profile, AProfileFileIsWhatTheParticipantRuns)
{
  NodeOptions o = options("profile", "/");
  o.profile_file = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/profiles/localhost_udp.xml";
  Node node(o);
  if (loaded_elsewhere(node, o.profile_file)) GTEST_SKIP() << "this process loaded " << node.profile() << " first";
  const auto qos = node.participant()->get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);  // UDP only: no shared memory
  EXPECT_NE(
      std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(qos.transport().user_transports[0]),
      nullptr);
}

TEST(Profile, AFileWithoutADefaultParticipantProfileIsAnInputError)
{
  const std::string file = curvetrack::test::make_temp_dir("profile") + "/no_default.xml";
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="not_the_default"><rtps><name>x</name></rtps></participant>
</profiles></dds>
)";
  NodeOptions o = options("profile", "/");
  o.profile_file = file;
  try {
    Node node(o);
    if (loaded_elsewhere(node, file)) GTEST_SKIP() << "this process loaded " << node.profile() << " first";
    FAIL() << "a profile without is_default_profile was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is_default_profile"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}
