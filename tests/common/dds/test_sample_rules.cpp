// The rules of dds/sample_rules.hpp (no DDS), and the subscription guard that applies them.
#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <vector>

#include "dds/node.hpp"
#include "dds/sample_rules.hpp"
#include "support/process.hpp"
#include "support/sample_messages.hpp"

namespace curvetrack::dds {
namespace {

namespace msg = curvetrack_msgs::msg;
using namespace std::chrono_literals;

// "field: why" of the first broken rule, or "" if the sample passes.
template <class Msg>
std::string problem(const Msg& m)
{
  const auto p = sample_problem(m);
  return p ? p->field + ": " + p->why : "";
}

msg::VehicleState good_state()
{
  msg::VehicleState s;
  s.x(120.0);
  s.y(-40.0);
  s.psi(0.3);
  s.v(19.0);
  s.status(msg::VehicleState_Constants::STATUS_OK);
  return s;
}

TEST(SampleRules, EverySampleOfTheTestSequencePasses)
{
  // The deterministic samples the integration tests send (values within +-1000, codes 0 and 1).
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    for_each_message_type([&](auto tag) {
      using Msg = typename decltype(tag)::type;
      EXPECT_EQ(problem(test::make_sample<Msg>(seed)), "") << MessageTraits<Msg>::kName << " seed " << seed;
    });
  }
  EXPECT_EQ(problem(good_state()), "");
}

TEST(SampleRules, AbsurdNumbersAreRefusedNamingTheField)
{
  msg::VehicleState s = good_state();
  s.x(1e300);
  EXPECT_EQ(problem(s), "x: 1e+300 is beyond +-1e+07 m");
  s = good_state();
  s.y(-1e300);
  EXPECT_EQ(problem(s), "y: -1e+300 is beyond +-1e+07 m");
  s = good_state();
  s.covariance()[48] = -2e12;
  EXPECT_EQ(problem(s), "covariance[48]: -2e+12 is beyond +-1e+12");
  // NaN and inf are refused in every field, including those no service reads.
  s = good_state();
  s.v(std::numeric_limits<double>::infinity());
  EXPECT_EQ(problem(s), "v: non-finite value inf");
  s.x(std::nan(""));
  EXPECT_EQ(problem(s), "x: non-finite value nan");
  s = good_state();
  s.covariance()[3] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(problem(s), "covariance[3]: non-finite value -inf");
  s = good_state();
  s.x(sample_limits::kCoordinate);  // the limit itself passes
  EXPECT_EQ(problem(s), "");

  msg::Path p;
  p.v_d(18.0);
  p.control_points().resize(4);
  p.control_points()[3].x(1e300);
  EXPECT_EQ(problem(p), "control_points[3].x: 1e+300 is beyond +-1e+07 m");
  p.control_points()[3].x(0.0);
  p.box().w_max(-1e30);
  EXPECT_EQ(problem(p), "box.w_max: -1e+30 is beyond +-10000 rad/s");

  msg::Policy pol;
  pol.weights() = {1.0, 2.0, 1e200};
  EXPECT_EQ(problem(pol), "weights[2]: 1e+200 is beyond +-1e+12");
  msg::ControlCommand c;
  c.u_w(-1e300);
  EXPECT_EQ(problem(c), "u_w: -1e+300 is beyond +-10000 rad/s");
  msg::IrlSample irl;
  irl.e_end()[2] = 1e300;
  EXPECT_EQ(problem(irl), "e_end[2]: 1e+300 is beyond +-10000 rad");
}

TEST(SampleRules, UnusableStampsAreRefusedInEveryTimeField)
{
  msg::VehicleState s = good_state();
  s.header().stamp().nanosec(1'000'000'000u);
  EXPECT_EQ(problem(s), "header.stamp: nanosec 1000000000 is not below 1e9");
  s.header().stamp().nanosec(0);
  s.header().stamp().sec(-1);
  EXPECT_EQ(problem(s), "header.stamp: sec -1 is before the epoch");
  msg::ControlCommand c;
  c.state_stamp().nanosec(2'000'000'000u);
  EXPECT_EQ(problem(c), "state_stamp: nanosec 2000000000 is not below 1e9");
  msg::Clock clock;
  EXPECT_EQ(problem(clock), "");
  clock.clock().sec(-5);
  EXPECT_EQ(problem(clock), "clock: sec -5 is before the epoch");
}

TEST(SampleRules, AStampFarBeyondTheSystemClockIsRefusedInEveryTimeField)
{
  const std::int64_t now = 1'800'000'000LL * 1'000'000'000LL;
  msg::VehicleState s = good_state();
  s.header().stamp().sec(1'800'003'600);  // an hour ahead: two hosts' clocks may disagree that much
  EXPECT_FALSE(future_stamp_problem(s, now));
  s.header().stamp().nanosec(1);
  ASSERT_TRUE(future_stamp_problem(s, now));
  EXPECT_EQ(future_stamp_problem(s, now)->field, "header.stamp");
  EXPECT_EQ(future_stamp_problem(s, now)->why,
            "sec 1800003600 is more than 3600 s beyond this host's clock (1800000000 s)");
  s.header().stamp().sec(120);  // sim time, steady time: behind the system clock
  EXPECT_FALSE(future_stamp_problem(s, now));
  msg::ControlCommand c;
  c.state_stamp().sec(2'100'000'000);
  EXPECT_EQ(future_stamp_problem(c, now)->field, "state_stamp");
  msg::Clock clock;
  clock.clock().sec(2'100'000'000);
  EXPECT_EQ(future_stamp_problem(clock, now)->field, "clock");
  msg::Policy no_header_check_needed;
  EXPECT_FALSE(future_stamp_problem(no_header_check_needed, now));
}

TEST(SampleRules, TheSubscriptionRefusesAFutureStamp)
{
  NodeOptions o;
  o.name = "future";
  o.ns = "/future";
  o.domain_id = test::test_domain_id();
  Node node(o);
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::int32_t> delivered;
  auto sub = node.create_subscription<msg::VehicleState>("state", QosPreset::reliable(10),
                                                         [&](const msg::VehicleState& s, const MessageInfo&) {
                                                           std::lock_guard<std::mutex> lock(m);
                                                           delivered.push_back(s.header().stamp().sec());
                                                           cv.notify_all();
                                                         });
  auto pub = node.create_publisher<msg::VehicleState>("state", QosPreset::reliable(10));
  ASSERT_TRUE(pub->wait_for_subscribers(1, 5s));
  msg::VehicleState s = good_state();
  s.header().stamp().sec(2'100'000'000);  // 2036
  ASSERT_TRUE(pub->publish(s));
  s.header().stamp().sec(12);
  ASSERT_TRUE(pub->publish(s));
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return !delivered.empty(); }));
  }
  EXPECT_EQ(delivered, std::vector<std::int32_t>{12});
  EXPECT_EQ(node.rejections()->count("/future/state"), 1u);
}

TEST(SampleRules, AConditionNumberMayBeInfiniteButNotNan)
{
  msg::LearnerStatus st;
  st.condition_number(std::numeric_limits<double>::infinity());  // a singular batch
  EXPECT_EQ(problem(st), "");
  st.condition_number(std::nan(""));
  EXPECT_EQ(problem(st), "condition_number: non-finite value nan");
  st.condition_number(1e300);
  EXPECT_EQ(problem(st), "condition_number: 1e+300 is beyond +-1e+12");
}

TEST(SampleRules, CodesOutsideTheIdlConstantsAreRefused)
{
  msg::VehicleState s = good_state();
  s.status(msg::VehicleState_Constants::STATUS_FAILED);
  EXPECT_EQ(problem(s), "");
  s.status(4);
  EXPECT_EQ(problem(s), "status: code 4 is not defined (0..3)");
  msg::SimCommand c;
  c.kind(msg::SimCommand_Constants::KIND_SET_WIND);
  c.gusts(msg::SimCommand_Constants::GUSTS_MODERATE);
  EXPECT_EQ(problem(c), "");
  c.kind(5);
  EXPECT_EQ(problem(c), "kind: code 5 is not defined (0..4)");
  c.kind(0);
  c.gusts(255);
  EXPECT_EQ(problem(c), "gusts: code 255 is not defined (0..2)");
  msg::EpisodeStart e;
  e.kind(2);  // PAUSE is a SimCommand, never an episode start
  EXPECT_EQ(problem(e), "kind: code 2 is not defined (0..1)");
  msg::Diagnostics d;
  d.level(4);
  EXPECT_EQ(problem(d), "level: code 4 is not defined (0..3)");
}

TEST(SampleRules, OversizedSequencesAndStringsAreRefused)
{
  msg::MissionRequest r;
  r.waypoints().resize(1000000);
  EXPECT_EQ(problem(r), "waypoints: 1000000 elements, more than the 10000 allowed");
  r.waypoints().resize(sample_limits::kPathPoints);
  EXPECT_EQ(problem(r), "");
  msg::Path p;
  p.samples().resize(sample_limits::kPathSamples + 1);
  EXPECT_EQ(problem(p), "samples: 100001 elements, more than the 100000 allowed");
  msg::Policy pol;
  pol.basis_params().resize(1000000);
  EXPECT_EQ(problem(pol), "basis_params: 1000000 elements, more than the 10000 allowed");
  msg::Diagnostics d;
  d.counters().resize(sample_limits::kCounters + 1);
  EXPECT_EQ(problem(d), "counters: 10001 elements, more than the 10000 allowed");
  msg::SimCommand c;
  c.vehicle(std::string(5000, 'x'));
  EXPECT_EQ(problem(c), "vehicle: 5000 bytes, more than the 4096 allowed");
  msg::Gnss g;
  g.header().frame_id(std::string(4097, '\xff'));
  EXPECT_EQ(problem(g), "header.frame_id: 4097 bytes, more than the 4096 allowed");
}

TEST(SampleRules, AGnssSampleWithoutFixIsNotCheckedFurther)
{
  msg::Gnss g;
  g.fix(false);
  g.x(1e300);  // "no fix: the other fields are meaningless"
  EXPECT_EQ(problem(g), "");
  g.fix(true);
  EXPECT_EQ(problem(g), "x: 1e+300 is beyond +-1e+07 m");
}

TEST(SampleRules, TheSubscriptionDropsAndCountsASampleThatBreaksARule)
{
  NodeOptions o;
  o.name = "rules";
  o.ns = "/rules";
  o.domain_id = test::test_domain_id();
  Node node(o);
  std::mutex m;
  std::condition_variable cv;
  std::vector<double> delivered;
  auto sub = node.create_subscription<msg::VehicleState>("state", QosPreset::reliable(10),
                                                         [&](const msg::VehicleState& s, const MessageInfo&) {
                                                           std::lock_guard<std::mutex> lock(m);
                                                           delivered.push_back(s.x());
                                                           cv.notify_all();
                                                         });
  auto pub = node.create_publisher<msg::VehicleState>("state", QosPreset::reliable(10));
  ASSERT_TRUE(pub->wait_for_subscribers(1, 5s));
  msg::VehicleState s = good_state();
  s.x(1e300);
  ASSERT_TRUE(pub->publish(s));
  s = good_state();
  s.status(7);
  ASSERT_TRUE(pub->publish(s));
  s = good_state();
  ASSERT_TRUE(pub->publish(s));
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 5s, [&] { return !delivered.empty(); }));
  }
  EXPECT_EQ(delivered, std::vector<double>{120.0});
  EXPECT_EQ(sub->received_count(), 3u);
  EXPECT_EQ(sub->rejected_count(), 2u);
  EXPECT_EQ(node.rejections()->count("/rules/state"), 2u);
}

}  // namespace
}  // namespace curvetrack::dds
