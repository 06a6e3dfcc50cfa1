// Strangers on the domain, over real processes: a foreign Fast DDS 2.9 application (its own type,
// its own TypeObject, none of ours) and Fast DDS' Discovery Server must survive discovering our
// participants, and ours must keep working. Fast DDS 2.9 participants crashed (SIGSEGV in
// PDP::check_and_notify_type_discovery) on the type information ours used to announce.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kTrainingPath = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml";
const std::string kLocalhostProfile = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/profiles/localhost.xml";

std::unique_ptr<ChildProcess> start(const std::string& path, std::vector<std::string> args,
                                    std::map<std::string, std::string> env = {})
{
  args.insert(args.begin(), path);
  return std::make_unique<ChildProcess>(std::move(args), std::move(env));
}

std::string discovery_server()
{
  for (const char* dir : {"/usr/bin", "/usr/local/bin"}) {
    std::string p = std::string(dir) + "/fast-discovery-server";
    if (std::filesystem::exists(p)) return p;
  }
  return {};
}

void expect_clean_stop(ChildProcess& p)
{
  ASSERT_TRUE(p.running()) << p.describe();
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait_for_exit(10s), std::optional<int>(0)) << p.describe();
}

}  // namespace

TEST(ForeignParticipants, AForeignFastDdsApplicationSurvivesOurServicesAndTheyKeepWorking)
{
  auto planner = start(bin("curvetrack-planner"), {"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath});
  ASSERT_TRUE(planner->wait_for_output("published path", 30s)) << planner->describe();
  auto controller = start(bin("curvetrack-controller"), {"--ns", "/uav1"});
  // It joins while the services run, discovers them and their endpoints, and leaves.
  auto stranger = start(bin("curvetrack-foreign-participant"), {"--seconds", "6"},
                        {{"FASTRTPS_DEFAULT_PROFILES_FILE", kLocalhostProfile}});
  const auto rc = stranger->wait_for_exit(40s);
  ASSERT_TRUE(rc.has_value()) << stranger->describe();
  EXPECT_EQ(*rc, 0) << "the foreign participant did not survive (139 is SIGSEGV)\n" << stranger->describe();
  const std::string seen = stranger->output();
  EXPECT_NE(seen.find("discovered participant /uav1/planner"), std::string::npos) << seen;
  EXPECT_NE(seen.find("discovered writer rt/uav1/mission/path [curvetrack_msgs::msg::dds_::Path_]"), std::string::npos)
      << seen;
  EXPECT_NE(seen.find("discovered reader rt/uav1/state"), std::string::npos) << seen;
  EXPECT_NE(seen.find("survived"), std::string::npos) << seen;
  // Ours got its TypeObject and survived too: the controller has the path, a new reader gets it.
  EXPECT_TRUE(controller->wait_for_output("path 1 (", 20s)) << controller->describe();
  auto echo = start(bin("curvetrack-topic"), {"echo", "/uav1/mission/path", "--once", "--timeout", "20"});
  EXPECT_EQ(echo->wait_for_exit(30s), std::optional<int>(0)) << echo->describe();
  EXPECT_NE(echo->output().find("path_id: 1\n"), std::string::npos) << echo->describe();
  expect_clean_stop(*controller);
  expect_clean_stop(*planner);
}

TEST(ForeignParticipants, TheFastDdsDiscoveryServerServesPlannerControllerAndTopicEchoAndStaysUp)
{
  const std::string server_exe = discovery_server();
  if (server_exe.empty()) GTEST_SKIP() << "fast-discovery-server (Debian fastdds-tools) is not installed";
  // A port of this test process's own (its domain is its own too), so parallel tests never meet.
  const std::string port = std::to_string(11811 + curvetrack::test::test_domain_id());
  auto server = start(server_exe, {"-i", "0", "-l", "127.0.0.1", "-p", port});
  const std::map<std::string, std::string> client{{"ROS_DISCOVERY_SERVER", "127.0.0.1:" + port}};
  auto planner = start(bin("curvetrack-planner"), {"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath}, client);
  ASSERT_TRUE(planner->wait_for_output("published path", 30s)) << planner->describe();
  auto controller = start(bin("curvetrack-controller"), {"--ns", "/uav1"}, client);
  EXPECT_TRUE(controller->wait_for_output("path 1 (", 30s)) << controller->describe() << server->describe();
  // The tool in the SUPER_CLIENT role (deploy/profiles/discovery_super_client.xml, on this port):
  // a plain client hears of no publisher of a topic it has no reader on yet.
  std::string profile_text;
  {
    std::ifstream in(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/profiles/discovery_super_client.xml");
    profile_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string::size_type at = profile_text.find("<port>11811</port>");
  ASSERT_NE(at, std::string::npos) << "the super client profile names no server port 11811";
  profile_text.replace(at, std::strlen("<port>11811</port>"), "<port>" + port + "</port>");
  const std::string profile = curvetrack::test::make_temp_dir("super-client") + "/super_client.xml";
  std::ofstream(profile) << profile_text;
  auto echo = start(bin("curvetrack-topic"),
                    {"echo", "/uav1/mission/path", "--once", "--timeout", "30", "--dds-profile", profile});
  EXPECT_EQ(echo->wait_for_exit(40s), std::optional<int>(0)) << echo->describe() << server->describe();
  EXPECT_NE(echo->output().find("path_id: 1\n"), std::string::npos) << echo->describe();
  ASSERT_TRUE(server->running()) << "the Discovery Server died\n" << server->describe();
  expect_clean_stop(*controller);
  expect_clean_stop(*planner);
  server->signal(SIGINT);
  EXPECT_TRUE(server->wait_for_exit(10s).has_value()) << server->describe();
}
