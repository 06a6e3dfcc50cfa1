// Two simulated hosts: network namespaces joined by a veth pair that this test creates and
// removes itself. Processes in them talk with the UDP-only profile (no SHM across "hosts"),
// and the traffic never leaves this machine.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

int run(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

class TwoHosts : public ::testing::Test {
 protected:
  void SetUp() override
  {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces";
    if (run("command -v ip") != 0) GTEST_SKIP() << "needs iproute2 (ip)";
    const std::string id = std::to_string(getpid() % 100000);
    a_ = "cta" + id;
    b_ = "ctb" + id;
    const std::string va = "cva" + id, vb = "cvb" + id;  // interface names: at most 15 characters
    const int subnet = 100 + static_cast<int>(getpid() % 150);
    addr_a_ = "10.231." + std::to_string(subnet) + ".1";
    addr_b_ = "10.231." + std::to_string(subnet) + ".2";
    created_ = true;
    const std::string steps[] = {
        "ip netns add " + a_,
        "ip netns add " + b_,
        "ip link add " + va + " type veth peer name " + vb,
        "ip link set " + va + " netns " + a_,
        "ip link set " + vb + " netns " + b_,
        "ip -n " + a_ + " addr add " + addr_a_ + "/24 dev " + va,
        "ip -n " + b_ + " addr add " + addr_b_ + "/24 dev " + vb,
        "ip -n " + a_ + " link set lo up",
        "ip -n " + b_ + " link set lo up",
        "ip -n " + a_ + " link set " + va + " up",
        "ip -n " + b_ + " link set " + vb + " up",
    };
    for (const auto& step : steps)
      if (run(step) != 0) GTEST_SKIP() << "cannot set up network namespaces here: " << step;
  }

  void TearDown() override
  {
    if (!created_) return;
    run("ip netns del " + a_);  // removes the veth pair with it
    run("ip netns del " + b_);
  }

  std::unique_ptr<ChildProcess> in_host(const std::string& ns, std::vector<std::string> args)
  {
    std::vector<std::string> argv = {"/usr/bin/env", "ip", "netns", "exec", ns, bin("curvetrack-dds-probe")};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--dds-profile");
    argv.push_back(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/profiles/udp.xml");
    return std::make_unique<ChildProcess>(argv);
  }

  std::string a_, b_, addr_a_, addr_b_;
  bool created_ = false;
};

}  // namespace

TEST_F(TwoHosts, EveryTypeCrossesTheLinkWithTheUdpProfile)
{
  const std::string go = curvetrack::test::make_temp_dir("curvetrack-go") + "/go";
  auto listener = in_host(a_, {"listen", "--types", "all", "--seed", "11", "--count", "2", "--wait-publishers", "1",
                               "--timeout-ms", "20000"});
  auto talker = in_host(b_, {"talk", "--types", "all", "--seed", "11", "--count", "2", "--wait-subscribers", "1",
                             "--go-file", go, "--timeout-ms", "20000", "--stay"});
  ASSERT_TRUE(listener->wait_for_output("matched", 30s)) << listener->describe() << talker->describe();
  std::ofstream(go) << "go\n";
  const auto rc = listener->wait_for_exit(30s);
  ASSERT_TRUE(rc.has_value()) << listener->describe();
  EXPECT_EQ(*rc, 0) << listener->describe() << talker->describe();
  EXPECT_NE(listener->output().find("all-equal"), std::string::npos) << listener->describe();
  talker->signal(SIGTERM);
  EXPECT_EQ(talker->wait_for_exit(5s), std::optional<int>(0)) << talker->describe();
}

// Not tested on purpose: the localhost profile between two namespaces of one machine. They share
// /dev/shm, so its SHM transport connects them — they are one host for SHM (see
// docs/deployment.md); real separate hosts use udp.xml.
