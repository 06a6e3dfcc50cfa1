// Another vendor's DDS on our topics: Cyclone DDS 0.10 (curvetrack-cyclone-peer, C, the ROS 2
// type names curvetrack_msgs::msg::dds_::<Type>_) reads the controller's tracking status and writes
// a MissionRequest that the planner accepts, over real processes. They run in a network namespace
// that has only lo: on a host with another interface Fast DDS announces that interface's address
// even with its whitelist at 127.0.0.1, and a Cyclone bound to lo could not reach it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

int run(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

const std::string kTrainingPath = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml";
const std::string kCycloneConfig =
    "file://" + std::string(CURVETRACK_SOURCE_DIR) + "/tests/integration/interop/cyclone_loopback.xml";

class CycloneDds : public ::testing::Test {
 protected:
  void SetUp() override
  {
    if (!std::filesystem::exists(bin("curvetrack-cyclone-peer")))
      GTEST_SKIP() << "curvetrack-cyclone-peer not built: Cyclone DDS (cyclonedds-dev) was not found at configure time";
    if (geteuid() != 0) GTEST_SKIP() << "needs root to create a network namespace";
    ns_ = "ctcy" + std::to_string(getpid() % 100000);
    if (run("ip netns add " + ns_) != 0) GTEST_SKIP() << "cannot create a network namespace here";
    created_ = true;
    ASSERT_EQ(run("ip -n " + ns_ + " link set lo up"), 0);
  }
  void TearDown() override
  {
    processes_.clear();  // SIGTERM, then SIGKILL, before the namespace goes
    if (created_) run("ip netns del " + ns_);
  }

  ChildProcess& start(const std::string& path, std::vector<std::string> args,
                      std::map<std::string, std::string> env = {})
  {
    std::vector<std::string> argv = {"/usr/bin/env", "ip", "netns", "exec", ns_, path};
    argv.insert(argv.end(), args.begin(), args.end());
    processes_.push_back(std::make_unique<ChildProcess>(std::move(argv), std::move(env)));
    return *processes_.back();
  }

  std::string ns_;
  bool created_ = false;
  std::vector<std::unique_ptr<ChildProcess>> processes_;
};

}  // namespace

TEST_F(CycloneDds, ReadsTrackingAndWritesAMissionRequestThePlannerAccepts)
{
  ChildProcess& planner = start(bin("curvetrack-planner"), {"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath});
  ASSERT_TRUE(planner.wait_for_output("published path 1 ", 30s)) << planner.describe();
  ChildProcess& sim = start(bin("curvetrack-sim"), {"--ns", "/uav1", "-p", "mode:=realtime", "-p",
                                                    "publish_state:=true", "-p", "duration:=120"});
  ChildProcess& ctrl = start(bin("curvetrack-controller"), {"--ns", "/uav1"});
  ASSERT_TRUE(ctrl.wait_for_output("path 1 ", 30s)) << ctrl.describe() << sim.describe();

  ChildProcess& peer = start(bin("curvetrack-cyclone-peer"), {std::to_string(curvetrack::test::test_domain_id()), "3"},
                             {{"CYCLONEDDS_URI", kCycloneConfig}});
  const auto rc = peer.wait_for_exit(90s);
  ASSERT_TRUE(rc.has_value()) << peer.describe();
  EXPECT_EQ(*rc, 0) << peer.describe() << ctrl.describe() << planner.describe();
  // Cyclone decoded our CDR: the path the controller flies, its frame.
  EXPECT_NE(peer.output().find("tracking path_id=1 "), std::string::npos) << peer.describe();
  EXPECT_NE(peer.output().find(" frame_id=enu\n"), std::string::npos) << peer.describe();
  EXPECT_NE(peer.output().find("request written"), std::string::npos) << peer.describe();
  // ... and the planner decoded Cyclone's: the four waypoints, the box and v_d of the request.
  EXPECT_TRUE(planner.wait_for_output(
      "published path 2 on /uav1/mission/path (mission/request, length 2526.09 m, v_d 19 m/s, box [15, 25] x +-0.5)",
      20s))
      << planner.describe();
  EXPECT_TRUE(ctrl.wait_for_output("path 2 ", 20s)) << "the controller flies the new path\n" << ctrl.describe();
  for (ChildProcess* p : {&ctrl, &sim, &planner}) {
    ASSERT_TRUE(p->running()) << p->describe();
    p->signal(SIGTERM);
    EXPECT_EQ(p->wait_for_exit(10s), std::optional<int>(0)) << p->describe();
  }
}
