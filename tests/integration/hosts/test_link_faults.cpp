// Issue 12 point 3: packet loss on the ground link, and a 10 s cut of it, during realtime flights of
// the split (deploy/launch/split_flight.yaml). nftables in the vehicle's namespace drops 5 % or 20 %
// of the packets in and out of the link while the vehicle flies (or the link goes down for 10 s);
// the onboard loop (estimator -> controller -> sim, all on the vehicle) must not lose a control
// step: the vehicle's own recording holds a command for every state the estimator published once
// the loop is up. The ground recording stays a valid file; how much of the flight it got is
// printed. Root, iproute2 and nft only; skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "dds/message_pubsub_types.hpp"
#include "dds/message_types.hpp"
#include "mcap/indexed_reader.hpp"
#include "metrics/gaps.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kRepo = CURVETRACK_SOURCE_DIR;

std::string netns_unavailable()
{
  if (geteuid() != 0) return "needs root to create network namespaces";
  if (std::system("command -v ip >/dev/null 2>&1") != 0) return "needs iproute2 (ip)";
  if (std::system("command -v nft >/dev/null 2>&1") != 0) return "needs nftables (nft)";
  const std::string probe = "ctprobe" + std::to_string(getpid());
  if (std::system(("ip netns add " + probe + " >/dev/null 2>&1").c_str()) != 0) return "ip netns add fails here";
  const int nft = std::system(("ip netns exec " + probe + " nft add table inet ctprobe >/dev/null 2>&1").c_str());
  std::system(("ip netns del " + probe + " >/dev/null 2>&1").c_str());
  if (nft != 0) return "nft cannot add a table in a network namespace here";
  return "";
}

std::string command_output(const std::string& cmd)
{
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

// The processes still running in the flight's namespaces, each with its state and the kernel
// function it waits in: for the failure message of a flight that does not end.
std::string still_running(const std::string& ground, const std::string& vehicle)
{
  std::string out;
  for (const std::string& ns : {ground, vehicle})
    out += "--- in " + ns + " ---\n" +
           command_output("pids=$(ip netns pids " + ns +
                          " 2>/dev/null | tr '\\n' ,); [ -n \"$pids\" ] && ps -o pid,stat,wchan:24,etime,args -p "
                          "\"${pids%,}\"");
  return out;
}

// Packets the rules dropped so far ("counter packets N bytes M ... drop"), summed; -1 if unreadable.
long long dropped_packets(const std::string& ns)
{
  const std::string text = command_output("ip netns exec " + ns + " nft list table inet ctloss 2>/dev/null");
  if (text.empty()) return -1;
  long long total = 0;
  for (std::size_t at = text.find("counter packets "); at != std::string::npos;
       at = text.find("counter packets ", at + 1))
    total += std::stoll(text.substr(at + 16));
  return total;
}

template <class Msg>
bool decode(const std::vector<std::uint8_t>& bytes, Msg& msg)
{
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  typename curvetrack::dds::MessageTraits<Msg>::PubSubType type;
  return type.deserialize(&payload, &msg);
}

std::int64_t ns_of(const builtin_interfaces::msg::Time& t)
{
  return std::int64_t{t.sec()} * 1'000'000'000LL + t.nanosec();
}

// The vehicle's recording: its states, and the commands computed for each.
struct Onboard {
  std::vector<std::int64_t> states;      // header stamps [ns], in recording order
  std::map<std::int64_t, int> commands;  // state_stamp -> commands computed for it
  std::size_t safe = 0, truth = 0;
  std::uint32_t last_policy_version = 0;  // of the last command recorded
  std::size_t first = 0;    // states before the controller's first command
  std::size_t without = 0;  // states after it (but the last) without a command
  std::string which;        // those, for the failure message
};

Onboard read_onboard(const std::string& file)
{
  Onboard o;
  curvetrack::mcap::IndexedReader reader(file);
  reader.for_each_message([&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) {
    if (c.topic == "/uav1/state") {
      curvetrack_msgs::msg::VehicleState s;
      ASSERT_TRUE(decode(m.data, s));
      o.states.push_back(ns_of(s.header().stamp()));
    } else if (c.topic == "/uav1/control/command") {
      curvetrack_msgs::msg::ControlCommand cmd;
      ASSERT_TRUE(decode(m.data, cmd));
      ++o.commands[ns_of(cmd.state_stamp())];
      if (cmd.safe_mode()) ++o.safe;
      o.last_policy_version = cmd.policy_version();
    } else if (c.topic == "/uav1/sim/truth") {
      ++o.truth;
    }
  });
  // In realtime the sim does not wait for the controller: until the controller has the mission
  // (from the ground, found within an SPDP announcement period) its states get no command. From
  // its first command on, every state must get one (the last may have been cut by the stop).
  while (o.first < o.states.size() && !o.commands.count(o.states[o.first])) ++o.first;
  for (std::size_t i = o.first; i + 1 < o.states.size(); ++i)
    if (!o.commands.count(o.states[i])) {
      ++o.without;
      o.which += " " + std::to_string(i) + " (t " + std::to_string(o.states[i] * 1e-9) + ")";
    }
  return o;
}

// The pass mark of every fault: from the controller's first command on, every state the onboard
// loop produced got its command, whatever the link did.
::testing::AssertionResult onboard_loop_complete(const Onboard& o, std::size_t min_states)
{
  if (o.states.size() <= min_states)
    return ::testing::AssertionFailure() << "the onboard recording holds too little of the flight: " << o.states.size()
                                         << " states";
  if (o.first >= o.states.size()) return ::testing::AssertionFailure() << "no state got a command";
  if (o.without != 0)
    return ::testing::AssertionFailure() << o.without << " states without a command after the first command (state "
                                         << o.first << "), of " << o.states.size() << ":" << o.which;
  return ::testing::AssertionSuccess();
}

// The largest value read_counter() returns while the flight runs (the counters of a namespace
// the launcher deletes at the end of the flight), read every 200 ms for at most 120 s.
long long max_while_running(ChildProcess& flight, const std::function<long long()>& read_counter)
{
  long long most = 0;
  for (auto deadline = std::chrono::steady_clock::now() + 120s;
       flight.running() && std::chrono::steady_clock::now() < deadline;) {
    most = std::max(most, read_counter());
    std::this_thread::sleep_for(200ms);
  }
  return most;
}

// The ground recording: messages per topic, and the receive time of the first vehicle state
// received at or after t_ns (the ground's own topics, e.g. the planner's diagnostics, do not count).
struct Ground {
  std::map<std::string, std::size_t> count;
  std::uint64_t first_state_after = 0;
  std::size_t n(const std::string& topic) const { return count.count(topic) ? count.at(topic) : 0u; }
};

Ground read_ground(const std::string& file, std::uint64_t t_ns = 0)
{
  Ground g;
  curvetrack::mcap::IndexedReader reader(file);
  reader.for_each_message([&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) {
    ++g.count[c.topic];
    if (t_ns && c.topic == "/uav1/state" && m.log_time >= t_ns &&
        (g.first_state_after == 0 || m.log_time < g.first_state_after))
      g.first_state_after = m.log_time;
  });
  return g;
}

// The gaps of one topic's receive times in a recording, by curvetrack-mcap-info --gaps' rule.
curvetrack::metrics::Gaps topic_gaps(const std::string& file, const std::string& topic)
{
  curvetrack::mcap::IndexedReader reader(file);
  std::vector<double> t;
  reader.for_each_message([&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) {
    if (c.topic == topic) t.push_back(static_cast<double>(m.log_time) * 1e-9);
  });
  return curvetrack::metrics::find_gaps(t, curvetrack::metrics::kRecordingGapRule);
}

// Waits until the ground recorder's latest "[recorder@ground] received N" line says N >= count.
bool recorder_received_at_least(ChildProcess& flight, std::uint64_t count, std::chrono::seconds timeout)
{
  const std::string key = "[recorder@ground] received ";
  for (auto deadline = std::chrono::steady_clock::now() + timeout; std::chrono::steady_clock::now() < deadline;) {
    const std::string out = flight.output();
    const std::size_t at = out.rfind(key);
    if (at != std::string::npos && std::stoull(out.substr(at + key.size())) >= count) return true;
    if (!flight.running()) return false;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

std::uint64_t wall_now_ns()
{
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

std::unique_ptr<ChildProcess> realtime_split_flight(const std::string& dir, const std::string& duration,
                                                    const std::string& ground, const std::string& vehicle)
{
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{kRepo + "/deploy/launch/curvetrack-launch", kRepo + "/deploy/launch/split_flight.yaml",
                               "mode:=realtime", "duration:=" + duration, "record:=" + dir + "/ground.mcap",
                               "record_vehicle:=" + dir + "/onboard.mcap", "ground_ns:=" + ground,
                               "vehicle_ns:=" + vehicle},
      std::map<std::string, std::string>{{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
}

std::string missing_executable()
{
  for (const char* exe :
       {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim", "curvetrack-recorder"})
    if (::access(bin(exe).c_str(), X_OK) != 0) return std::string(exe) + " is not built";
  return "";
}

}  // namespace

class LinkLoss : public ::testing::TestWithParam<int> {};  // percent of the link's packets dropped

TEST_P(LinkLoss, OnTheGroundLinkCostsTheOnboardLoopNoControlStep)
{
  const std::string percent = std::to_string(GetParam());
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable(); !why.empty()) GTEST_SKIP() << why;
  const std::string dir = curvetrack::test::make_temp_dir("link-faults");
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctlg" + id, vehicle = "ctlv" + id;
  auto flight = realtime_split_flight(dir, "20", ground, vehicle);
  ASSERT_TRUE(flight->wait_for_output("[sim@vehicle] curvetrack-sim: running", 60s)) << flight->describe();

  // That share of the link's packets, both ways, dropped at the vehicle's end while it flies.
  std::ofstream(dir + "/loss.nft")
      << "table inet ctloss {\n"
         "  chain in { type filter hook input priority 0; iifname \"ct-link\" numgen random mod 100 < "
      << percent
      << " counter drop; }\n"
         "  chain out { type filter hook output priority 0; oifname \"ct-link\" numgen random mod 100 < "
      << percent
      << " counter drop; }\n"
         "}\n";
  ASSERT_EQ(std::system(("ip netns exec " + vehicle + " nft -f " + dir + "/loss.nft").c_str()), 0)
      << flight->describe();
  const long long dropped = max_while_running(*flight, [&] { return dropped_packets(vehicle); });
  EXPECT_GT(dropped, 0) << "the rules dropped nothing: no fault was made";
  ASSERT_EQ(flight->wait_for_exit(30s), std::optional<int>(0)) << still_running(ground, vehicle) << flight->describe();
  EXPECT_FALSE(std::filesystem::exists("/run/netns/" + vehicle) || std::filesystem::exists("/run/netns/" + ground));

  const Onboard o = read_onboard(dir + "/onboard.mcap");
  EXPECT_TRUE(onboard_loop_complete(o, 500));  // of a 20 s flight at 50 Hz
  // The ground recording is a complete file; what it holds of the flight is a figure, not a pass mark.
  const Ground g = read_ground(dir + "/ground.mcap");
  EXPECT_EQ(g.n("/uav1/mission/path"), 1u);
  std::cout << "[ figures ] " << percent << " % loss on the link: at least " << dropped
            << " packets dropped; onboard: " << o.states.size() << " states, the first " << o.first
            << " before the controller's first command, " << o.without << " uncommanded after it, " << o.commands.size()
            << " commanded, " << o.safe << " safe-mode commands, " << o.truth
            << " truth; ground recording: " << g.n("/uav1/sim/truth") << " truth, " << g.n("/uav1/state") << " states, "
            << g.n("/uav1/control/command") << " commands\n";
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Percent, LinkLoss, ::testing::Values(5, 20));

// The qdisc's drops and overlimits on the vehicle's end of the link, summed; -1 if unreadable.
long long tbf_throttled(const std::string& ns)
{
  const std::string text = command_output("ip netns exec " + ns + " tc -s qdisc show dev ct-link 2>/dev/null");
  const auto after = [&](const std::string& key) -> long long {
    const auto at = text.find(key);
    return at == std::string::npos ? -1 : std::stoll(text.substr(at + key.size()));
  };
  const long long dropped = after("dropped "), over = after("overlimits ");
  return dropped < 0 || over < 0 ? -1 : dropped + over;
}

// Bandwidth: a token bucket (TBF; tc netem is absent on this kernel) of 64 kbit/s on the vehicle's
// end of the link, far below what the vehicle sends the ground at 50 Hz.
TEST(LinkFaults, A64KbitLinkCostsTheOnboardLoopNoControlStep)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable(); !why.empty()) GTEST_SKIP() << why;
  if (std::system("command -v tc >/dev/null 2>&1") != 0) GTEST_SKIP() << "needs tc (iproute2)";
  const std::string dir = curvetrack::test::make_temp_dir("link-tbf");
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctbg" + id, vehicle = "ctbv" + id;
  auto flight = realtime_split_flight(dir, "20", ground, vehicle);
  ASSERT_TRUE(flight->wait_for_output("[sim@vehicle] curvetrack-sim: running", 60s)) << flight->describe();
  // Throttled once the controller flies the mission: the mission comes from the ground, and a
  // bucket this small, already full of the vehicle's 50 Hz traffic, can hold back the discovery
  // and acknowledgements that deliver it past the end of the flight (it did once on a loaded
  // machine). What the test measures is the onboard loop under a throttled link, not discovery.
  ASSERT_TRUE(flight->wait_for_output("path 1 (", 30s)) << flight->describe();
  ASSERT_EQ(std::system(
                ("ip netns exec " + vehicle + " tc qdisc add dev ct-link root tbf rate 64kbit burst 4kb latency 100ms")
                    .c_str()),
            0)
      << flight->describe();
  const long long throttled = max_while_running(*flight, [&] { return tbf_throttled(vehicle); });
  EXPECT_GT(throttled, 0) << "the token bucket held nothing back: no fault was made";
  ASSERT_EQ(flight->wait_for_exit(30s), std::optional<int>(0)) << still_running(ground, vehicle) << flight->describe();

  const Onboard o = read_onboard(dir + "/onboard.mcap");
  EXPECT_TRUE(onboard_loop_complete(o, 500));  // of a 20 s flight at 50 Hz
  const Ground g = read_ground(dir + "/ground.mcap");
  EXPECT_EQ(g.n("/uav1/mission/path"), 1u);
  std::cout << "[ figures ] 64 kbit/s link: " << throttled
            << " packets dropped or held (drops + overlimits); onboard: " << o.states.size() << " states, the first "
            << o.first << " before the controller's first command, " << o.without << " uncommanded after it, " << o.safe
            << " safe-mode commands; ground recording: " << g.n("/uav1/sim/truth") << " truth, " << g.n("/uav1/state")
            << " states, " << g.n("/uav1/control/command") << " commands\n";
  std::filesystem::remove_all(dir);
}

// A 10 s cut: the vehicle's end of the link goes down mid-flight and comes back. The onboard loop
// goes on; the ground station gets data again once the link is back (the figure: how long after).
TEST(LinkFaults, ATenSecondCutCostsTheOnboardLoopNoControlStepAndTheGroundCatchesUp)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable(); !why.empty()) GTEST_SKIP() << why;
  const std::string dir = curvetrack::test::make_temp_dir("link-cut");
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctcg" + id, vehicle = "ctcv" + id;
  auto flight = realtime_split_flight(dir, "30", ground, vehicle);
  ASSERT_TRUE(flight->wait_for_output("[sim@vehicle] curvetrack-sim: running", 60s)) << flight->describe();
  // Down once the controller flies the mission (it comes from the ground: cut before, the vehicle
  // gets no command until the link is back) and the ground records, for 10 s of wall time.
  ASSERT_TRUE(flight->wait_for_output("path 1 (", 30s)) << flight->describe();
  // ... and once the ground has recorded a few seconds of the vehicle's streams (its recorder's
  // "received N" lines; the latched path alone is 1), so that the cut falls inside the recording.
  ASSERT_TRUE(recorder_received_at_least(*flight, 300, 60s)) << flight->describe();
  ASSERT_EQ(std::system(("ip -n " + vehicle + " link set ct-link down").c_str()), 0) << flight->describe();
  const std::uint64_t down_ns = wall_now_ns();
  std::this_thread::sleep_for(10s);
  ASSERT_EQ(std::system(("ip -n " + vehicle + " link set ct-link up").c_str()), 0) << flight->describe();
  const std::uint64_t up_ns = wall_now_ns();
  ASSERT_EQ(flight->wait_for_exit(120s), std::optional<int>(0)) << still_running(ground, vehicle) << flight->describe();
  EXPECT_FALSE(std::filesystem::exists("/run/netns/" + vehicle) || std::filesystem::exists("/run/netns/" + ground));

  const Onboard o = read_onboard(dir + "/onboard.mcap");
  EXPECT_TRUE(onboard_loop_complete(o, 1000));  // of a 30 s flight at 50 Hz
  const Ground g = read_ground(dir + "/ground.mcap", up_ns);
  ASSERT_GT(g.first_state_after, 0u) << "the ground got no vehicle state after the link came back";
  // During the cut nothing of the vehicle arrives (a sample received then would mean no cut was made).
  const Ground during = read_ground(dir + "/ground.mcap", down_ns + 1'000'000'000ULL);
  EXPECT_GE(during.first_state_after, up_ns) << "the ground got vehicle states during the cut";
  EXPECT_EQ(g.n("/uav1/mission/path"), 1u);
  // The cut is visible in the ground recording as a gap of about its length in the vehicle's streams.
  const curvetrack::metrics::Gaps state_gaps = topic_gaps(dir + "/ground.mcap", "/uav1/state");
  EXPECT_GE(state_gaps.gaps, 1u);
  EXPECT_GT(state_gaps.longest, 8.0);
  ChildProcess info({bin("curvetrack-mcap-info"), dir + "/ground.mcap", "--gaps"});
  ASSERT_EQ(info.wait_for_exit(60s), std::optional<int>(0)) << info.describe();
  EXPECT_NE(info.output().find("gaps:"), std::string::npos) << info.output();
  EXPECT_NE(info.output().find("/uav1/state  " + std::to_string(state_gaps.gaps) + " gap(s)"), std::string::npos)
      << info.output();
  std::cout << "[ figures ] 10 s cut: the ground recording's /uav1/state has " << state_gaps.gaps
            << " gap(s), the longest " << state_gaps.longest << " s (curvetrack-mcap-info --gaps)\n";
  std::cout << "[ figures ] 10 s cut: the ground's first vehicle state "
            << static_cast<double>(g.first_state_after - up_ns) * 1e-9
            << " s after the link came back; onboard: " << o.states.size() << " states, the first " << o.first
            << " before the controller's first command, " << o.without << " uncommanded after it, " << o.safe
            << " safe-mode commands; ground recording: " << g.n("/uav1/sim/truth") << " truth, " << g.n("/uav1/state")
            << " states, " << g.n("/uav1/control/command") << " commands, " << g.n("/uav1/sensors/imu") << " imu, "
            << g.n("/uav1/control/tracking") << " tracking\n";
  std::filesystem::remove_all(dir);
}

// A 10 s cut while the learner on the ground learns from the flight (learn:=true; a short
// training of 4 batches of 24 samples, learner_params). The onboard loop goes on; once the link is
// back the learner gets the vehicle's samples again, learns its next versions from them and
// finishes; the controller flies its last version.
TEST(LinkFaults, ATenSecondCutWhileTheGroundLearnsCostsTheOnboardLoopNoControlStepAndTheLearnerResumes)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable(); !why.empty()) GTEST_SKIP() << why;
  if (::access(bin("curvetrack-learner").c_str(), X_OK) != 0) GTEST_SKIP() << "curvetrack-learner is not built";
  const std::string dir = curvetrack::test::make_temp_dir("link-learn");
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctlg" + id, vehicle = "ctlv" + id;
  // Plain improvement (a version per batch, whatever the air) and no probe: 4 versions after the first.
  std::ofstream(dir + "/short_training.yaml") << "learner:\n"
                                                 "  ros__parameters:\n"
                                                 "    improvement: plain\n"
                                                 "    batch_size: 24\n"
                                                 "    max_iterations: 4\n"
                                                 "    episode_duration: 8.0\n"
                                                 "    probe: {episodes: 0}\n"
                                                 "    reset_retry: 0.5\n";
  ChildProcess flight(
      {kRepo + "/deploy/launch/curvetrack-launch", kRepo + "/deploy/launch/split_flight.yaml", "learn:=true",
       "mode:=realtime", "out:=" + dir, "learner_params:=" + dir + "/short_training.yaml",
       "record_vehicle:=" + dir + "/onboard.mcap", "ground_ns:=" + ground, "vehicle_ns:=" + vehicle},
      {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
  // Down once the learner has learnt from the flight once, for 10 s of wall time.
  ASSERT_TRUE(flight.wait_for_output("curvetrack-learner: iteration 1 version 2", 120s))
      << still_running(ground, vehicle) << flight.describe();
  ASSERT_EQ(std::system(("ip -n " + vehicle + " link set ct-link down").c_str()), 0) << flight.describe();
  std::this_thread::sleep_for(10s);
  const std::size_t before_up = flight.output().size();
  ASSERT_EQ(std::system(("ip -n " + vehicle + " link set ct-link up").c_str()), 0) << flight.describe();
  ASSERT_EQ(flight.wait_for_exit(180s), std::optional<int>(0)) << still_running(ground, vehicle) << flight.describe();

  const std::string out = flight.output();
  const std::string after_cut = out.substr(before_up);
  std::size_t learnt_after = 0;
  for (auto at = after_cut.find("curvetrack-learner: iteration "); at != std::string::npos;
       at = after_cut.find("curvetrack-learner: iteration ", at + 1))
    ++learnt_after;
  EXPECT_GE(learnt_after, 1u) << "the learner learnt nothing once the link was back:\n" << flight.describe();
  const std::string done = "curvetrack-learner: done: stopped at iteration 4, version ";
  const auto done_at = out.find(done);
  ASSERT_NE(done_at, std::string::npos) << flight.describe();
  const auto final_version = static_cast<std::uint32_t>(std::stoul(out.substr(done_at + done.size())));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/flight_policy.yaml"));

  const Onboard o = read_onboard(dir + "/onboard.mcap");
  EXPECT_TRUE(onboard_loop_complete(o, 1500));  // 4 batches of 12 s of flight, the cut among them
  EXPECT_EQ(o.last_policy_version, final_version) << "the controller did not fly the learner's last version";
  std::cout << "[ figures ] 10 s cut while learning: " << learnt_after
            << " version(s) learnt after the link came back, the last " << final_version
            << "; onboard: " << o.states.size() << " states, " << o.without << " uncommanded after the first command, "
            << o.safe << " safe-mode commands\n";
  std::filesystem::remove_all(dir);
}
