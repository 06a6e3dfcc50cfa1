// Malformed samples from another participant of the domain, over real processes and Fast DDS
// (localhost profile): the service that reads them drops them, counts them per topic in its
// diagnostics (rejected_samples:<topic>), logs the topic and the field once, and keeps running.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/Diagnostics.h"
#include "curvetrack_msgs/Path.h"
#include "dds/node.hpp"
#include "mcap/indexed_reader.hpp"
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

// As start(), at the lowest CPU priority (nice 19).
std::unique_ptr<ChildProcess> start_niced(const std::string& tool, std::vector<std::string> args)
{
  auto p = start(tool, std::move(args));
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(p->pid()), 19);
  return p;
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
  EXPECT_EQ(counter_value(yaml, "rejected_states"), 0) << "refused by the rules before the controller saw them\n"
                                                       << yaml;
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

namespace {

namespace msg = curvetrack_msgs::msg;

// The test process as one more peer of the fuzzed flight: the controller's commands, the
// mission's box and every service's diagnostics counters. Its own readers apply the rules too,
// so the fuzz samples on these topics do not reach it.
class FlightWatch {
 public:
  FlightWatch() : node_(curvetrack::dds::NodeOptions{"fuzz_watch", "/", curvetrack::test::test_domain_id(), ""})
  {
    using curvetrack::dds::MessageInfo;
    using curvetrack::dds::QosPreset;
    commands_ = node_.create_subscription<msg::ControlCommand>(
        "/uav1/control/command", QosPreset::reliable(100), [this](const msg::ControlCommand& m, const MessageInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++commands_seen_;
          const bool inside = box_ && std::isfinite(m.u_v()) && std::isfinite(m.u_w()) &&
                              m.u_v() >= box_->v_min() - 1e-9 && m.u_v() <= box_->v_max() + 1e-9 &&
                              std::fabs(m.u_w()) <= box_->w_max() + 1e-9;
          if (!inside && outside_.size() < 10)
            outside_.push_back(std::to_string(m.u_v()) + ", " + std::to_string(m.u_w()));
          if (!inside) ++commands_outside_;
          changed_.notify_all();
        });
    path_ = node_.create_subscription<msg::Path>("/uav1/mission/path", QosPreset::latched(),
                                                 [this](const msg::Path& m, const MessageInfo&) {
                                                   std::lock_guard<std::mutex> lock(mutex_);
                                                   if (!box_) box_ = m.box();
                                                   ++paths_;
                                                   changed_.notify_all();
                                                 });
    // The vehicle's services publish in /uav1, the learner (which serves every vehicle) at the root.
    for (const char* topic : {"/uav1/diagnostics", "/diagnostics"})
      diagnostics_.push_back(node_.create_subscription<msg::Diagnostics>(
          topic, QosPreset::reliable(100), [this](const msg::Diagnostics& m, const MessageInfo&) {
            std::lock_guard<std::mutex> lock(mutex_);
            auto& counters = counters_[m.service()];
            for (const auto& c : m.counters()) counters[c.name()] = c.value();
            changed_.notify_all();
          }));
  }

  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, pred);
  }
  // Under the lock (inside wait's predicate) or after locked().
  long counter(const std::string& service, const std::string& name) const
  {
    const auto s = counters_.find(service);
    if (s == counters_.end()) return -1;
    const auto c = s->second.find(name);
    return c == s->second.end() ? 0 : static_cast<long>(c->second);
  }
  std::unique_lock<std::mutex> locked() { return std::unique_lock<std::mutex>(mutex_); }
  std::string counters_text() const
  {
    std::string s;
    for (const auto& [service, counters] : counters_)
      for (const auto& [name, value] : counters)
        if (value != 0)
          s.append(service).append(" ").append(name).append(" = ").append(std::to_string(value)).append("\n");
    return s;
  }

  std::size_t commands_seen_ = 0, commands_outside_ = 0, paths_ = 0;
  std::vector<std::string> outside_;
  std::optional<msg::InputBox> box_;

 private:
  curvetrack::dds::Node node_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::map<std::string, std::int64_t>> counters_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::ControlCommand>> commands_;
  std::unique_ptr<curvetrack::dds::Subscription<msg::Path>> path_;
  std::vector<std::unique_ptr<curvetrack::dds::Subscription<msg::Diagnostics>>> diagnostics_;
};

// A fuzz target: the type, its topic, the readers to wait for (the services that read it, the
// recorder, this test) and the services whose rejected_samples:<topic> must count it (none: only
// the recorder reads it, which records what is on the wire).
struct FuzzTarget {
  const char* type;
  const char* topic;
  int readers;
  std::vector<const char*> services;
};

}  // namespace

TEST(HostileSamples, SeededFuzzOfEveryTypeDuringALockstepFlightIsRefusedCountedAndSurvived)
{
  // 10^4 malformed samples of each of the 16 types (tests/support/hostile_samples.hpp, seed 11)
  // on the topics of /uav1, while planner, sim (6-DOF fixed wing, lockstep), estimator,
  // controller, learner and recorder fly and record. Every sample carries a defect the receiver
  // must refuse; test_hostile_samples.cpp of tests/common/dds proves, without DDS, that the rules
  // refuse each of them (a Policy with a wrong basis is the controller's check).
  const std::string params = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/params/";
  const std::string dir = curvetrack::test::make_temp_dir("fuzz");
  FlightWatch watch;
  // The recorder reads the three types that no service reads (the others would only double the
  // fuzz test's load on a 2-core machine).
  auto recorder = start(
      "curvetrack-recorder",
      {"-o", dir + "/fuzz.mcap", "-p", "allow:=[/uav1/diagnostics, /diagnostics, /learner/status, /uav1/sim/truth]"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 30s)) << recorder->describe();
  auto planner = start("curvetrack-planner", {"--ns", "/uav1", "--params-file", params + "planner_hil.yaml",
                                              "--params-file", params + "airframe_hil.yaml"});
  auto estimator = start("curvetrack-estimator", {"--ns", "/uav1", "--params-file", params + "estimator.yaml"});
  auto controller = start("curvetrack-controller",
                          {"--ns", "/uav1", "--params-file", params + "controller.yaml", "-p",
                           "policy_file:=" + std::string(CURVETRACK_SOURCE_DIR) + "/deploy/policies/default.yaml"});
  auto learner = start("curvetrack-learner", {"--params-file", params + "learner_flight.yaml", "-p", "training:=false",
                                              "-p", "output_policy:=" + dir + "/policy.yaml"});
  ASSERT_TRUE(planner->wait_for_output("published path", 30s)) << planner->describe();
  // The lockstep loop runs as fast as the machine allows; at a lower priority it leaves the
  // services the time to take the fuzz samples (on a loaded 2-core machine it would starve them).
  auto sim = start_niced("curvetrack-sim",
                         {"--ns", "/uav1", "--params-file", params + "sim_fixed_wing.yaml", "--params-file",
                          params + "airframe_hil.yaml", "-p", "duration:=0", "-p", "initial_poses:=[0, 0, 0, 15]"});
  const std::vector<ChildProcess*> services{planner.get(), estimator.get(), controller.get(), learner.get(), sim.get()};
  const std::vector<std::string> names{"planner", "estimator", "controller", "learner", "sim"};
  // The flight runs, and what the services send each other passes the rules.
  ASSERT_TRUE(watch.wait(
      [&] {
        if (watch.commands_seen_ < 200 || !watch.box_) return false;
        for (const auto& n : names)
          if (watch.counter(n, "rejected_samples") < 0) return false;
        return true;
      },
      60s))
      << sim->describe() << controller->describe() << estimator->describe() << watch.counters_text();
  std::size_t commands_before = 0;
  {
    auto lock = watch.locked();
    for (const auto& n : names)
      EXPECT_EQ(watch.counter(n, "rejected_samples"), 0) << n << "\n" << watch.counters_text();
    commands_before = watch.commands_seen_;
  }

  const std::vector<FuzzTarget> targets{
      {"Airspeed", "/uav1/sensors/airspeed", 1, {"estimator"}},
      {"Gnss", "/uav1/sensors/gnss", 1, {"estimator"}},
      {"Imu", "/uav1/sensors/imu", 1, {"estimator"}},
      {"Clock", "/clock", 2, {"controller", "estimator"}},
      {"VehicleState", "/uav1/state", 1, {"controller"}},
      {"EpisodeStart", "/uav1/sim/episode", 3, {"controller", "estimator", "learner"}},
      {"Path", "/uav1/mission/path", 4, {"controller", "learner", "sim"}},
      {"Policy", "/uav1/learning/policy", 1, {"controller"}},
      {"IrlSample", "/uav1/learning/samples", 1, {"learner"}},
      {"ControlCommand", "/uav1/control/command", 2, {"sim"}},
      {"SimCommand", "/uav1/sim/command", 1, {"sim"}},
      {"TrackingStatus", "/uav1/control/tracking", 1, {"sim"}},
      {"MissionRequest", "/uav1/mission/request", 1, {"planner"}},
      {"Diagnostics", "/uav1/diagnostics", 2, {}},
      {"Diagnostics", "/diagnostics", 2, {}},
      {"LearnerStatus", "/learner/status", 1, {}},
      {"SimTruth", "/uav1/sim/truth", 1, {}},
  };
  std::vector<std::string> args{"fuzz", "--seed", "11", "--count", "10000", "--timeout-ms", "60000"};
  for (const auto& t : targets) {
    args.emplace_back("--target");
    args.push_back(std::string(t.type) + ":" + t.topic + ":" + std::to_string(t.readers));
  }
  auto fuzzer = start("curvetrack-dds-probe", args);
  ASSERT_EQ(fuzzer->wait_for_exit(600s), std::optional<int>(0)) << fuzzer->describe();
  // Every sample was written, each with a defect.
  for (const auto& t : targets)
    EXPECT_NE(fuzzer->output().find(std::string("fuzzed ") + t.type + " " + t.topic + " 10000 "), std::string::npos)
        << fuzzer->output();

  // Each service counted the samples of each topic it reads (a reader may have lost some to its
  // history depth under load, never counted more than were sent), and the flight flew on.
  const auto all_counted = [&] {
    for (const auto& t : targets)
      for (const char* s : t.services)
        if (watch.counter(s, std::string("rejected_samples:") + t.topic) < 1) return false;
    return watch.counter("controller", "rejected_policies") >= 1 && watch.commands_seen_ > commands_before + 200;
  };
  ASSERT_TRUE(watch.wait(all_counted, 60s)) << watch.counters_text() << fuzzer->output();
  {
    auto lock = watch.locked();
    for (const auto& t : targets)
      for (const char* s : t.services)
        EXPECT_LE(watch.counter(s, std::string("rejected_samples:") + t.topic), 10000) << s << " " << t.topic;
    // The flight's commands stayed inside the mission's box, and no refused path replaced it.
    EXPECT_EQ(watch.commands_outside_, 0u) << ::testing::PrintToString(watch.outside_);
    EXPECT_EQ(watch.paths_, 1u);
    // No refused sample was applied: no sim/command reset the vehicle, no EpisodeStart began an
    // episode, no Path replaced the mission's.
    EXPECT_EQ(watch.counter("sim", "resets"), 0);
    EXPECT_EQ(watch.counter("controller", "episodes"), 1);
    EXPECT_EQ(watch.counter("controller", "paths_applied"), 1);
    std::cout << watch.counters_text();
  }
  const std::string planner_out = planner->output();
  EXPECT_EQ(planner_out.find("published path", planner_out.find("published path") + 1), std::string::npos)
      << planner_out;

  // Every service is still running and stops cleanly; none threw.
  for (std::size_t i = 0; i < services.size(); ++i) {
    SCOPED_TRACE(names[i]);
    EXPECT_EQ(services[i]->errors().find("terminate"), std::string::npos) << services[i]->errors();
    ASSERT_TRUE(services[i]->running()) << services[i]->describe();
  }
  sim->signal(SIGTERM);
  EXPECT_EQ(sim->wait_for_exit(30s), std::optional<int>(0)) << sim->describe();
  for (std::size_t i = 0; i + 1 < services.size(); ++i) {
    services[i]->signal(SIGTERM);
    EXPECT_EQ(services[i]->wait_for_exit(30s), std::optional<int>(0)) << names[i] << "\n" << services[i]->describe();
  }
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait_for_exit(60s), std::optional<int>(0)) << recorder->describe();
  // The recorder took the samples of the types that only it reads, as they were on the wire.
  std::map<std::string, std::uint64_t> recorded;
  curvetrack::mcap::IndexedReader reader(dir + "/fuzz.mcap");
  reader.for_each_message(
      [&](const curvetrack::mcap::Message&, const curvetrack::mcap::Channel& c) { ++recorded[c.topic]; });
  for (const auto& t : targets) {
    if (t.services.empty()) {
      EXPECT_GT(recorded[t.topic], 0u) << t.topic;
    }
  }
  std::filesystem::remove_all(dir);
}
