// Issue 12 point 3, first case: packet loss on the ground link during a realtime flight of the
// split (deploy/launch/split_flight.yaml). nftables in the vehicle's namespace drops 20 % of the
// packets in and out of the link while the vehicle flies; the onboard loop (estimator ->
// controller -> sim, all on the vehicle) must not lose a control step: the vehicle's own recording
// holds a command for every state the estimator published once the loop is up. The ground recording stays a valid
// file; how much of the flight it got is printed. Root, iproute2 and nft only; skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <set>
#include <thread>

#include "dds/message_types.hpp"
#include "mcap/indexed_reader.hpp"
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

// Packets the rules dropped so far ("counter packets N bytes M ... drop"), summed; -1 if unreadable.
long long dropped_packets(const std::string& ns)
{
  const std::string text = command_output("ip netns exec " + ns + " nft list table inet ctloss 2>/dev/null");
  if (text.empty()) return -1;
  long long total = 0;
  for (std::size_t at = text.find("counter packets "); at != std::string::npos; at = text.find("counter packets ", at + 1))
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

std::int64_t ns_of(const builtin_interfaces::msg::Time& t) { return std::int64_t{t.sec()} * 1'000'000'000LL + t.nanosec(); }

}  // namespace

TEST(LinkFaults, TwentyPercentLossOnTheGroundLinkCostsTheOnboardLoopNoControlStep)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  for (const char* exe :
       {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim", "curvetrack-recorder"})
    if (::access(bin(exe).c_str(), X_OK) != 0) GTEST_SKIP() << exe << " is not built";
  const std::string dir = curvetrack::test::make_temp_dir("link-faults");
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctlg" + id, vehicle = "ctlv" + id;
  ChildProcess flight({kRepo + "/deploy/launch/curvetrack-launch", kRepo + "/deploy/launch/split_flight.yaml", "mode:=realtime",
                       "duration:=20", "record:=" + dir + "/ground.mcap", "record_vehicle:=" + dir + "/onboard.mcap",
                       "ground_ns:=" + ground, "vehicle_ns:=" + vehicle},
                      {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
  ASSERT_TRUE(flight.wait_for_output("[sim@vehicle] curvetrack-sim: running", 60s)) << flight.describe();

  // 20 % of the link's packets, both ways, dropped at the vehicle's end while it flies.
  std::ofstream(dir + "/loss.nft") << "table inet ctloss {\n"
                                      "  chain in { type filter hook input priority 0; iifname \"ct-link\" numgen random mod 100 < 20 counter drop; }\n"
                                      "  chain out { type filter hook output priority 0; oifname \"ct-link\" numgen random mod 100 < 20 counter drop; }\n"
                                      "}\n";
  ASSERT_EQ(std::system(("ip netns exec " + vehicle + " nft -f " + dir + "/loss.nft").c_str()), 0) << flight.describe();
  // The drop counters, read until the launcher deletes the namespace at the end of the flight.
  long long dropped = 0;
  for (auto deadline = std::chrono::steady_clock::now() + 120s; flight.running() && std::chrono::steady_clock::now() < deadline;) {
    dropped = std::max(dropped, dropped_packets(vehicle));
    std::this_thread::sleep_for(200ms);
  }
  EXPECT_GT(dropped, 0) << "the rules dropped nothing: no fault was made";
  const auto rc = flight.wait_for_exit(30s);
  ASSERT_EQ(rc, std::optional<int>(0)) << flight.describe();
  EXPECT_FALSE(std::filesystem::exists("/run/netns/" + vehicle) || std::filesystem::exists("/run/netns/" + ground));

  // The vehicle's recording: a command for every state (the last one may have been cut by the stop).
  std::vector<std::int64_t> states;
  std::map<std::int64_t, int> commands;  // state_stamp -> commands computed for it
  std::size_t safe = 0, truth = 0;
  curvetrack::mcap::IndexedReader onboard(dir + "/onboard.mcap");
  onboard.for_each_message([&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) {
    if (c.topic == "/uav1/state") {
      curvetrack_msgs::msg::VehicleState s;
      ASSERT_TRUE(decode(m.data, s));
      states.push_back(ns_of(s.header().stamp()));
    } else if (c.topic == "/uav1/control/command") {
      curvetrack_msgs::msg::ControlCommand cmd;
      ASSERT_TRUE(decode(m.data, cmd));
      ++commands[ns_of(cmd.state_stamp())];
      if (cmd.safe_mode()) ++safe;
    } else if (c.topic == "/uav1/sim/truth") {
      ++truth;
    }
  });
  ASSERT_GT(states.size(), 500u) << "the onboard recording holds too little of a 20 s flight at 50 Hz";
  // In realtime the sim does not wait for the controller: until the controller has the mission
  // (from the ground, found within an SPDP announcement period) its states get no command. From
  // its first command on, every state must get one.
  std::size_t first = 0;
  while (first < states.size() && !commands.count(states[first])) ++first;
  ASSERT_LT(first, states.size()) << "no state got a command";
  std::size_t without = 0;
  std::string which;
  for (std::size_t i = first; i + 1 < states.size(); ++i)
    if (!commands.count(states[i])) {
      ++without;
      which += " " + std::to_string(i) + " (t " + std::to_string(states[i] * 1e-9) + ")";
    }
  EXPECT_EQ(without, 0u) << "states without a command after the first command (state " << first << "), of "
                         << states.size() << ":" << which;

  // The ground recording is a complete file; what it holds of the flight is a figure, not a pass mark.
  std::map<std::string, std::size_t> ground_count;
  curvetrack::mcap::IndexedReader ground_file(dir + "/ground.mcap");
  ground_file.for_each_message(
      [&](const curvetrack::mcap::Message&, const curvetrack::mcap::Channel& c) { ++ground_count[c.topic]; });
  EXPECT_EQ(ground_count["/uav1/mission/path"], 1u);
  std::cout << "[ figures ] 20 % loss on the link: at least " << dropped << " packets dropped; onboard: " << states.size()
            << " states, the first " << first << " before the controller's first command, " << without
            << " uncommanded after it, " << commands.size() << " commanded, " << safe << " safe-mode commands, " << truth
            << " truth; ground recording: " << ground_count["/uav1/sim/truth"] << " truth, " << ground_count["/uav1/state"]
            << " states, " << ground_count["/uav1/control/command"] << " commands\n";
  std::filesystem::remove_all(dir);
}
