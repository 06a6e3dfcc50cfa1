// Issue 12 point 2: the ground-station / vehicle split (deploy/launch/split_flight.yaml, multicast
// discovery on the link, and split_flight_discovery_server.yaml, the Fast DDS Discovery Server on
// the ground host) flies in lockstep exactly the one-host flight of fly_fixed_wing.yaml: the
// recordings hold the same truth, state and commands, byte for byte. The hosts are network
// namespaces that the launcher makes (root only; skipped otherwise, CI runs as root).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "mcap/indexed_reader.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kRepo = CURVETRACK_SOURCE_DIR;
const std::string kLauncher = kRepo + "/deploy/launch/curvetrack-launch";

std::unique_ptr<ChildProcess> launch(std::vector<std::string> args)
{
  args.insert(args.begin(), kLauncher);
  return std::make_unique<ChildProcess>(std::move(args),
                                        std::map<std::string, std::string>{{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
}

std::string netns_unavailable()
{
  if (geteuid() != 0) return "needs root to create network namespaces";
  if (std::system("command -v ip >/dev/null 2>&1") != 0) return "needs iproute2 (ip)";
  const std::string probe = "ctprobe" + std::to_string(getpid());
  if (std::system(("ip netns add " + probe + " >/dev/null 2>&1").c_str()) != 0) return "ip netns add fails here";
  std::system(("ip netns del " + probe + " >/dev/null 2>&1").c_str());
  return "";
}

std::string missing_executable(const std::vector<std::string>& names)
{
  for (const auto& n : names)
    if (::access(bin(n).c_str(), X_OK) != 0) return n + " is not built";
  return "";
}

// Payloads per topic, in recording order.
std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads(const std::string& file)
{
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> out;
  curvetrack::mcap::IndexedReader reader(file);
  reader.for_each_message(
      [&](const curvetrack::mcap::Message& m, const curvetrack::mcap::Channel& c) { out[c.topic].push_back(m.data); });
  return out;
}

struct TempDir {
  std::string dir = curvetrack::test::make_temp_dir("split-flight");
  ~TempDir() { std::filesystem::remove_all(dir); }
};

const std::vector<std::string> kFlight{"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller",
                                       "curvetrack-sim", "curvetrack-recorder"};

}  // namespace

class SplitFlight : public ::testing::TestWithParam<std::string> {};

TEST_P(SplitFlight, InLockstepItIsTheOneHostFlight)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable(kFlight); !why.empty()) GTEST_SKIP() << why;
  if (GetParam() == "split_flight_discovery_server.yaml" &&
      std::system("command -v fast-discovery-server >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs fast-discovery-server (fastdds-tools)";
  TempDir d;
  const std::string duration = "duration:=10";
  auto one = launch({kRepo + "/deploy/launch/fly_fixed_wing.yaml", duration, "record:=" + d.dir + "/one.mcap"});
  ASSERT_EQ(one->wait_for_exit(120s), std::optional<int>(0)) << one->describe();

  const std::string id = std::to_string(getpid());
  const std::string ground = "ctg" + id, vehicle = "ctv" + id;
  auto split = launch({kRepo + "/deploy/launch/" + GetParam(), duration, "record:=" + d.dir + "/split.mcap",
                       "ground_ns:=" + ground, "vehicle_ns:=" + vehicle});
  ASSERT_EQ(split->wait_for_exit(180s), std::optional<int>(0)) << split->describe();
  EXPECT_NE(split->output().find("[launch] summary (sim@vehicle): /uav1: 500 steps (10.0 s)"), std::string::npos)
      << split->output();
  EXPECT_FALSE(std::filesystem::exists("/run/netns/" + ground) || std::filesystem::exists("/run/netns/" + vehicle));

  // The one-line flight summaries agree, and so does every sample of the loop.
  const auto summary = [](const std::string& out) {
    const auto at = out.find("summary (sim");
    return at == std::string::npos ? std::string()
                                   : out.substr(out.find(':', at) + 1, out.find('\n', at) - out.find(':', at));
  };
  EXPECT_FALSE(summary(one->output()).empty()) << one->output();
  EXPECT_EQ(summary(split->output()), summary(one->output()));
  const auto a = payloads(d.dir + "/one.mcap");
  const auto b = payloads(d.dir + "/split.mcap");
  for (const char* topic : {"/uav1/sim/truth", "/uav1/state", "/uav1/control/command", "/uav1/control/tracking"}) {
    ASSERT_TRUE(a.count(topic)) << topic;
    ASSERT_TRUE(b.count(topic)) << topic;
    // Every step's truth, state and command (the tracking status starts once the estimator has a state).
    if (std::string(topic) != "/uav1/control/tracking") {
      EXPECT_EQ(a.at(topic).size(), 500u) << topic;
    }
    EXPECT_GT(a.at(topic).size(), 400u) << topic;
    EXPECT_EQ(b.at(topic).size(), a.at(topic).size()) << topic;
    EXPECT_TRUE(b.at(topic) == a.at(topic))
        << topic << ": the split flight's samples differ from the one-host flight's";
  }
  ASSERT_TRUE(b.count("/uav1/mission/path"));
  EXPECT_EQ(b.at("/uav1/mission/path"), a.at("/uav1/mission/path"));
}

INSTANTIATE_TEST_SUITE_P(Variants, SplitFlight,
                         ::testing::Values("split_flight.yaml", "split_flight_discovery_server.yaml"),
                         [](const auto& info) {
                           return info.param == "split_flight.yaml" ? "Multicast" : "DiscoveryServer";
                         });

// On the Discovery Server variant a tool on the ground host sees the vehicle's topics through the
// server with the SUPER_CLIENT profile, as docs/deployment.md tells a person to check.
TEST(SplitFlightDiscoveryServer, CurvetrackTopicOnTheGroundHostEchoesAVehicleTopic)
{
  if (const auto why = netns_unavailable(); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = missing_executable({"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller",
                                           "curvetrack-sim", "curvetrack-topic"});
      !why.empty())
    GTEST_SKIP() << why;
  if (std::system("command -v fast-discovery-server >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs fast-discovery-server (fastdds-tools)";
  const std::string id = std::to_string(getpid());
  const std::string ground = "ctdg" + id, vehicle = "ctdv" + id;
  // Long enough to be flying when the tool asks (it ends the flight with SIGINT).
  auto split = launch({kRepo + "/deploy/launch/split_flight_discovery_server.yaml", "duration:=100000",
                       "ground_ns:=" + ground, "vehicle_ns:=" + vehicle});
  ASSERT_TRUE(split->wait_for_output("[launch] started sim@vehicle", 60s)) << split->describe();
  ChildProcess topic({"/usr/bin/env", "ip", "netns", "exec", ground, bin("curvetrack-topic"), "echo",
                      "/uav1/control/command", "--once", "--timeout", "60", "--dds-profile",
                      kRepo + "/deploy/profiles/udp_link_super_client.xml"});
  const auto rc = topic.wait_for_exit(90s);
  split->signal(SIGINT);
  EXPECT_EQ(rc, std::optional<int>(0)) << topic.describe() << split->describe();
  EXPECT_NE(topic.output().find("header"), std::string::npos) << topic.describe();
  EXPECT_EQ(split->wait_for_exit(30s), std::optional<int>(128 + SIGINT)) << split->describe();
  EXPECT_FALSE(std::filesystem::exists("/run/netns/" + ground) || std::filesystem::exists("/run/netns/" + vehicle));
}

// learn:=true is learn_flight.yaml split the same way: the learner on the ground ends the run, the
// vehicle flies the flight-learning controller and sim (a dry run: the learning itself is long).
TEST(SplitFlight, LearningPutsTheLearnerOnTheGroundAndTheLoopOnTheVehicle)
{
  if (const auto why = missing_executable({"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller",
                                           "curvetrack-sim", "curvetrack-learner"});
      !why.empty())
    GTEST_SKIP() << why;
  for (const char* file : {"split_flight.yaml", "split_flight_discovery_server.yaml"}) {
    auto p = launch({"--dry-run", kRepo + "/deploy/launch/" + file, "learn:=true", "out:=/tmp/x"});
    ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
    const std::string out = p->output();
    const std::string repo = std::filesystem::canonical(kRepo).string();
    std::string expected = "learner@ground (exit_with): ip netns exec ct-ground ";
    expected += bin("curvetrack-learner");
    expected += " --params-file ";
    expected += repo;
    expected += "/deploy/params/learner_flight.yaml -p output_policy:=/tmp/x/flight_policy.yaml";
    EXPECT_NE(out.find(expected), std::string::npos) << out;
    EXPECT_NE(out.find("controller@vehicle: ip netns exec ct-vehicle " + bin("curvetrack-controller") +
                       " --ns /uav1 --params-file " + repo + "/deploy/params/controller_flight.yaml"),
              std::string::npos)
        << out;
    std::string sim = "sim@vehicle: ip netns exec ct-vehicle ";
    sim += bin("curvetrack-sim");
    sim += " --ns /uav1 --params-file ";
    sim += repo;
    sim += "/deploy/params/airframe_hil.yaml --params-file ";
    sim += repo;
    sim += "/deploy/params/sim_flight_training.yaml";
    EXPECT_NE(out.find(sim), std::string::npos) << out;
    EXPECT_EQ(out.find("sim@vehicle (exit_with)"), std::string::npos) << out;  // the learner ends it
    EXPECT_EQ(out.find("controller@vehicle", out.find("controller@vehicle") + 1), std::string::npos)
        << "two controllers\n"
        << out;
  }
  // learner_params: a file read after learner_flight.yaml (left empty above: no second file).
  auto p = launch({"--dry-run", kRepo + "/deploy/launch/split_flight.yaml", "learn:=true", "out:=/tmp/x",
                   "learner_params:=" + kRepo + "/deploy/params/learner_training.yaml"});
  ASSERT_EQ(p->wait_for_exit(20s), std::optional<int>(0)) << p->describe();
  const std::string repo = std::filesystem::canonical(kRepo).string();
  EXPECT_NE(p->output().find("/deploy/params/learner_flight.yaml --params-file " + repo +
                             "/deploy/params/learner_training.yaml -p output_policy:="),
            std::string::npos)
      << p->output();
}
