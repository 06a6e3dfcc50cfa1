// The recorder loses no sample of a lockstep flight (issue 15): 20 short flights of the example's
// shape (planner, estimator, controller, 6-DOF sim with sensors) back to back, each recorded by a
// recorder started first, as a user would; every topic of the recording is counted against what
// the sim's run summary says was published (and, for the controller's and estimator's topics,
// against the steps: one state, one command, one tracking sample per step, none missing).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mcap/indexed_reader.hpp"
#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;
namespace mcap = curvetrack::mcap;

namespace {

const std::string kSource = CURVETRACK_SOURCE_DIR;

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "key: N" in the summary, searched from `from` on (the vehicle's block).
long long value_after(const std::string& text, const std::string& key, std::size_t from = 0)
{
  const std::regex re(key + ": ([0-9]+)");
  std::smatch m;
  const std::string tail = text.substr(from);
  if (!std::regex_search(tail, m, re)) return -1;
  return std::stoll(m[1]);
}

// Every message starts with a Header: its stamp is the first 8 bytes after the CDR encapsulation.
std::int64_t header_stamp_ns(const std::vector<std::uint8_t>& cdr)
{
  if (cdr.size() < 12) return -1;
  auto u32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(cdr[at]) | static_cast<std::uint32_t>(cdr[at + 1]) << 8 |
           static_cast<std::uint32_t>(cdr[at + 2]) << 16 | static_cast<std::uint32_t>(cdr[at + 3]) << 24;
  };
  return static_cast<std::int64_t>(static_cast<std::int32_t>(u32(4))) * 1'000'000'000LL + u32(8);
}

struct Recorded {
  std::map<std::string, std::uint64_t> count;            // topic -> messages
  std::map<std::string, std::set<std::int64_t>> stamps;  // topic -> distinct header stamps
};

Recorded read_recording(const std::string& file)
{
  Recorded r;
  mcap::IndexedReader reader(file);
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& c) {
    ++r.count[c.topic];
    r.stamps[c.topic].insert(header_stamp_ns(m.data));
  });
  return r;
}

bool have_all(std::string* missing)
{
  for (const char* n :
       {"curvetrack-planner", "curvetrack-estimator", "curvetrack-controller", "curvetrack-sim", "curvetrack-recorder"})
    if (::access(bin(n).c_str(), X_OK) != 0) {
      *missing = n;
      return false;
    }
  return true;
}

}  // namespace

TEST(LockstepRecording, TwentyFlightsBackToBackAreRecordedWithoutLosingASample)
{
  const std::string kRecorderTopics =
      std::string("recorder_topics:=[sim/truth, sim/episode, state, control/command, control/tracking, ") +
      "sensors/gnss, sensors/imu, sensors/airspeed]";
  std::string missing;
  if (!have_all(&missing)) GTEST_SKIP() << missing << " is not built";
  const std::string dir = curvetrack::test::make_temp_dir("curvetrack-recording");
  const std::string params = kSource + "/deploy/params/";
  constexpr int kFlights = 20;
  constexpr double kDuration = 10.0;  // sim seconds: 500 steps
  const std::int64_t dt_ns = 20'000'000;
  for (int flight = 0; flight < kFlights; ++flight) {
    SCOPED_TRACE("flight " + std::to_string(flight));
    const std::string file = dir + "/flight" + std::to_string(flight) + ".mcap";
    const std::string summary_file = dir + "/summary" + std::to_string(flight) + ".yaml";
    // The recorder first (everything of /uav1 but the IRL samples), then the flight.
    ChildProcess recorder(
        {bin("curvetrack-recorder"), "-o", file, "--namespaces", "/uav1", "--deny", "/uav1/learning/samples"});
    ASSERT_TRUE(recorder.wait_for_output("writing", 20s)) << recorder.describe();
    ChildProcess planner({bin("curvetrack-planner"), "--ns", "/uav1", "--params-file", params + "planner_hil.yaml",
                          "--params-file", params + "airframe_hil.yaml"});
    ChildProcess estimator({bin("curvetrack-estimator"), "--ns", "/uav1", "--params-file", params + "estimator.yaml"});
    ChildProcess controller({bin("curvetrack-controller"), "--ns", "/uav1", "--params-file", params + "controller.yaml",
                             "-p", "policy_file:=" + kSource + "/deploy/policies/default.yaml"});
    // The sim waits until the recorder reads every topic of the loop, sensors included.
    ChildProcess sim({bin("curvetrack-sim"), "--ns", "/uav1", "--params-file", params + "sim_fixed_wing.yaml",
                      "--params-file", params + "airframe_hil.yaml", "-p", "duration:=" + std::to_string(kDuration),
                      "-p", "initial_poses:=[0, 0, 0, 15]", "-p", "seed:=" + std::to_string(flight + 1), "-p",
                      "wait_for_recorder:=recorder", "-p", kRecorderTopics, "-p", "summary_file:=" + summary_file});
    const auto sim_rc = sim.wait_for_exit(120s);
    ASSERT_EQ(sim_rc, std::optional<int>(0)) << sim.describe() << controller.describe() << estimator.describe();
    for (ChildProcess* p : {&controller, &estimator, &planner}) p->signal(SIGTERM);
    for (ChildProcess* p : {&controller, &estimator, &planner}) p->wait_for_exit(20s);
    recorder.signal(SIGINT);
    ASSERT_EQ(recorder.wait_for_exit(30s), std::optional<int>(0)) << recorder.describe();
    EXPECT_EQ(sim.errors().find("recorder 'recorder' has no reader"), std::string::npos) << sim.errors();

    const std::string summary = read_file(summary_file);
    const std::size_t vehicle = summary.find("\"/uav1\":");
    ASSERT_NE(vehicle, std::string::npos) << summary;
    const long long steps = value_after(summary, "steps", vehicle);
    ASSERT_EQ(steps, static_cast<long long>(kDuration / 0.02)) << summary;
    EXPECT_EQ(value_after(summary, "lockstep_timeouts", vehicle), 0) << summary;
    const Recorded r = read_recording(file);
    // The sim's own topics: exactly what it published.
    for (const char* topic : {"sim/truth", "sim/episode", "sensors/gnss", "sensors/imu", "sensors/airspeed"}) {
      const long long published = value_after(summary, topic, vehicle);
      ASSERT_GT(published, 0) << topic << "\n" << summary;
      const auto got = r.count.find("/uav1/" + std::string(topic));
      EXPECT_EQ(got == r.count.end() ? 0 : static_cast<long long>(got->second), published) << topic;
    }
    // The estimator answers every /clock step with a state, the controller every state with a
    // command (and the commands the sim ignored were published too) and a tracking sample (from
    // its first usable state on): one per step, none missing.
    const auto& state = r.stamps.at("/uav1/state");
    EXPECT_EQ(static_cast<long long>(r.count.at("/uav1/state")), steps);
    EXPECT_EQ(static_cast<long long>(state.size()), steps);
    EXPECT_EQ(static_cast<long long>(r.count.at("/uav1/control/command")),
              steps + value_after(summary, "ignored_commands", vehicle));
    EXPECT_EQ(static_cast<long long>(r.stamps.at("/uav1/control/command").size()), steps);
    const auto& tracking = r.stamps.at("/uav1/control/tracking");
    ASSERT_FALSE(tracking.empty());
    EXPECT_EQ(*tracking.rbegin(), (steps - 1) * dt_ns);
    EXPECT_EQ(static_cast<long long>(tracking.size()), (*tracking.rbegin() - *tracking.begin()) / dt_ns + 1)
        << "tracking samples missing between " << *tracking.begin() << " and " << *tracking.rbegin() << " ns";
    EXPECT_EQ(r.count.at("/uav1/mission/path"), 1u);
    if (HasFailure()) {
      std::ostringstream counts;
      for (const auto& [topic, n] : r.count) counts << topic << ": " << n << "\n";
      ADD_FAILURE() << "recording:\n" << counts.str() << "summary:\n" << summary << recorder.describe();
      break;
    }
  }
  std::filesystem::remove_all(dir);
}
