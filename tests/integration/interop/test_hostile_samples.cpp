// Malformed samples from another participant of the domain, over real processes and Fast DDS
// (localhost profile): the service that reads them drops them, counts them per topic in its
// diagnostics (rejected_samples:<topic>), logs the topic and the field once, and keeps running.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

std::unique_ptr<ChildProcess> start(const std::string& tool, std::vector<std::string> args)
{
  args.insert(args.begin(), bin(tool));
  return std::make_unique<ChildProcess>(std::move(args));
}

// The value of the diagnostics counter `name` in a `curvetrack-topic echo` YAML message, or -1.
long counter_value(const std::string& yaml, const std::string& name)
{
  const std::regex re("- name: '" + std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\/])"), R"(\$&)") +
                      "'\n  value: (-?[0-9]+)\n");
  std::smatch m;
  return std::regex_search(yaml, m, re) ? std::stol(m[1]) : -1;
}

}  // namespace

TEST(HostileSamples, AStateWithNanosecOfTwoBillionIsCountedAndTheControllerKeepsRunning)
{
  // Before: time::from_idl threw std::invalid_argument on Fast DDS' listener thread and the
  // controller ended with "terminate called after throwing an instance of 'std::invalid_argument'".
  auto ctrl = start("curvetrack-controller", {"--ns", "/uav1"});
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/controller", 30s)) << ctrl->describe();
  auto bad = start("curvetrack-dds-probe",
                   {"talk", "--types", "VehicleState", "--topic", "/uav1/state", "--qos", "durable", "--stamp-nanosec",
                    "2000000000", "--count", "3", "--wait-subscribers", "1", "--timeout-ms", "30000", "--stay"});
  ASSERT_TRUE(bad->wait_for_output("done", 40s)) << bad->describe();
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/state sample rejected: header.stamp: nanosec 2000000000 is not below 1e9",
                                    20s,
                                    /*from_stderr=*/true))
      << ctrl->describe();
  // Its diagnostics say how many, per topic; then it is still running and stops cleanly.
  std::string yaml;
  long state_rejections = -1;
  for (int attempt = 0; attempt < 10 && state_rejections < 3; ++attempt) {
    auto echo = start("curvetrack-topic", {"echo", "/uav1/diagnostics", "--once", "--timeout", "20"});
    ASSERT_EQ(echo->wait_for_exit(30s), std::optional<int>(0)) << echo->describe();
    yaml = echo->output();
    state_rejections = counter_value(yaml, "rejected_samples:/uav1/state");
  }
  EXPECT_EQ(state_rejections, 3) << yaml;
  EXPECT_EQ(counter_value(yaml, "rejected_samples"), 3) << yaml;
  EXPECT_EQ(counter_value(yaml, "rejected_states"), 3) << yaml;
  // Logged once: three samples, one line.
  const std::string err = ctrl->errors();
  EXPECT_EQ(err.find("sample rejected"), err.rfind("sample rejected")) << err;
  EXPECT_EQ(err.find("terminate"), std::string::npos) << err;
  ASSERT_TRUE(ctrl->running()) << ctrl->describe();
  ctrl->signal(SIGTERM);
  EXPECT_EQ(ctrl->wait_for_exit(10s), std::optional<int>(0)) << ctrl->describe();
}
