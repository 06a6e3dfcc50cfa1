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

// The newest diagnostics message of node (e.g. "/uav1/planner") on /uav1/diagnostics, which every
// service of /uav1 publishes, as YAML; "" if none came within a few messages.
std::string diagnostics_of(const std::string& node)
{
  auto echo = start("curvetrack-topic", {"echo", "/uav1/diagnostics", "--count", "6", "--timeout", "20"});
  if (echo->wait_for_exit(40s) != std::optional<int>(0)) return "";
  const std::string out = echo->output();
  std::string found;
  for (std::size_t start_at = 0; start_at < out.size();) {
    std::size_t end = out.find("---\n", start_at);
    if (end == std::string::npos) end = out.size();
    const std::string doc = out.substr(start_at, end - start_at);
    if (doc.find("node: '" + node + "'\n") != std::string::npos) found = doc;
    start_at = end + 4;
  }
  return found;
}

const std::string kTrainingPath = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml";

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

TEST(HostileSamples, FiniteButAbsurdValuesAreRefusedByRuleAndCountedPerTopic)
{
  // dds/sample_rules.hpp: a position of 1e300, a status or kind code the IDL does not define, a
  // sequence of 20000 waypoints. Each is dropped before the service sees it, counted on its topic
  // and logged once with the field; the services keep running and keep their state.
  auto planner = start("curvetrack-planner", {"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath});
  ASSERT_TRUE(planner->wait_for_output("published path", 30s)) << planner->describe();
  auto ctrl = start("curvetrack-controller", {"--ns", "/uav1"});
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/controller", 30s)) << ctrl->describe();
  const auto send = [](const std::string& type, const std::string& topic, const std::string& qos,
                       const std::string& absurd, int count) {
    auto probe = start("curvetrack-dds-probe",
                       {"talk", "--types", type, "--topic", topic, "--qos", qos, "--absurd", absurd, "--count",
                        std::to_string(count), "--wait-subscribers", "1", "--timeout-ms", "30000"});
    EXPECT_EQ(probe->wait_for_exit(40s), std::optional<int>(0)) << probe->describe();
  };
  // The controller's readers of state and sim/episode are transient local: they get every sample.
  send("VehicleState", "/uav1/state", "durable", "position", 2);
  send("VehicleState", "/uav1/state", "durable", "code", 1);
  send("EpisodeStart", "/uav1/sim/episode", "latched", "code", 1);
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/state sample rejected: x: 1e+300 is beyond +-1e+07 m", 20s, true))
      << ctrl->describe();
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/state sample rejected: status: code 9 is not defined (0..3)", 20s, true))
      << ctrl->describe();
  ASSERT_TRUE(ctrl->wait_for_output("/uav1/sim/episode sample rejected: kind: code 9 is not defined (0..1)", 20s, true))
      << ctrl->describe();
  // The planner's request reader is volatile: a sample written before it matched the probe is not
  // delivered, so the probe sends until one has been counted.
  std::string planner_yaml;
  for (int attempt = 0; attempt < 5 && counter_value(planner_yaml, "rejected_samples:/uav1/mission/request") < 1;
       ++attempt) {
    send("MissionRequest", "/uav1/mission/request", "reliable", "oversized", 1);
    planner_yaml = diagnostics_of("/uav1/planner");
  }
  EXPECT_GE(counter_value(planner_yaml, "rejected_samples:/uav1/mission/request"), 1) << planner_yaml;
  EXPECT_EQ(counter_value(planner_yaml, "rejected_samples"),
            counter_value(planner_yaml, "rejected_samples:/uav1/mission/request"))
      << planner_yaml;
  EXPECT_TRUE(planner->wait_for_output(
      "/uav1/mission/request sample rejected: waypoints: 20000 elements, more than the 10000 allowed", 20s, true))
      << planner->describe();
  EXPECT_EQ(planner->output().find("published path", planner->output().find("published path") + 1), std::string::npos)
      << "the refused request replaced the path\n"
      << planner->describe();

  std::string ctrl_yaml;
  for (int attempt = 0; attempt < 10 && counter_value(ctrl_yaml, "rejected_samples") < 4; ++attempt)
    ctrl_yaml = diagnostics_of("/uav1/controller");
  EXPECT_EQ(counter_value(ctrl_yaml, "rejected_samples:/uav1/state"), 3) << ctrl_yaml;
  EXPECT_EQ(counter_value(ctrl_yaml, "rejected_samples:/uav1/sim/episode"), 1) << ctrl_yaml;
  EXPECT_EQ(counter_value(ctrl_yaml, "rejected_samples"), 4) << ctrl_yaml;
  EXPECT_EQ(counter_value(ctrl_yaml, "rejected_states"), 0) << "refused before the controller saw them\n" << ctrl_yaml;
  for (auto* p : {ctrl.get(), planner.get()}) {
    const std::string err = p->errors();
    EXPECT_EQ(err.find("terminate"), std::string::npos) << err;
    ASSERT_TRUE(p->running()) << p->describe();
    p->signal(SIGTERM);
    EXPECT_EQ(p->wait_for_exit(10s), std::optional<int>(0)) << p->describe();
  }
}
