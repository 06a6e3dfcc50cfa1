// Issue 5 tests 1-5: planner, sim, estimator, controller and learner as real processes over Fast
// DDS, in lockstep (fast and deterministic). The test process is one more DDS peer (Observer).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/VehicleState.h"
#include "flight_observer.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;
using flight_test::Observer;

namespace {

const std::string kSource = CURVETRACK_SOURCE_DIR;
const std::string kTrainingPath = kSource + "/deploy/paths/training.yaml";
const std::string kPolicy = kSource + "/deploy/policies/default.yaml";
const std::string kParams = kSource + "/deploy/params/";

bool have(const std::vector<std::string>& names, std::string* missing)
{
  for (const auto& n : names)
    if (::access(bin(n).c_str(), X_OK) != 0) {
      *missing = n;
      return false;
    }
  return true;
}

#define REQUIRE_EXECUTABLES(...)                                                    \
  do {                                                                              \
    std::string missing;                                                            \
    if (!have({__VA_ARGS__}, &missing)) GTEST_SKIP() << missing << " is not built"; \
  } while (0)

std::unique_ptr<ChildProcess> start(const std::string& name, std::vector<std::string> args)
{
  args.insert(args.begin(), bin(name));
  return std::make_unique<ChildProcess>(std::move(args));
}

std::unique_ptr<ChildProcess> planner(std::vector<std::string> extra = {})
{
  std::vector<std::string> args{"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath};
  args.insert(args.end(), extra.begin(), extra.end());
  return start("curvetrack-planner", args);
}

std::unique_ptr<ChildProcess> controller(std::vector<std::string> extra = {})
{
  std::vector<std::string> args{"--ns", "/uav1", "-p", "use_sim_time:=true"};
  args.insert(args.end(), extra.begin(), extra.end());
  return start("curvetrack-controller", args);
}

// Kinematic lockstep sim publishing the state itself (training set-up, no estimator).
std::unique_ptr<ChildProcess> kinematic_sim(double duration, std::vector<std::string> extra = {})
{
  std::vector<std::string> args{"--ns", "/uav1", "-p", "mode:=lockstep", "-p", "model:=kinematic", "-p", "publish_state:=true",
                                "-p", "publish_sensors:=false", "-p", "duration:=" + std::to_string(duration)};
  args.insert(args.end(), extra.begin(), extra.end());
  return start("curvetrack-sim", args);
}

void stop(std::unique_ptr<ChildProcess>& p)
{
  if (p && p->running()) {
    p->signal(SIGTERM);
    p->wait_for_exit(10s);
  }
}

// Learning from flight's loop but the learner and the sim (deploy/launch/learn_flight.yaml): the
// planner with the HIL mission and airframe, the flight controller and the estimator.
struct FlightLearningLoop {
  std::unique_ptr<ChildProcess> planner, controller, estimator;
  std::string describe() const { return controller->describe() + estimator->describe(); }
  void stop_all()
  {
    stop(estimator);
    stop(controller);
    stop(planner);
  }
};

FlightLearningLoop flight_learning_loop()
{
  FlightLearningLoop loop;
  loop.planner = start("curvetrack-planner", {"--ns", "/uav1", "--params-file", kParams + "planner_hil.yaml",
                                              "--params-file", kParams + "airframe_hil.yaml"});
  loop.controller =
      start("curvetrack-controller", {"--ns", "/uav1", "--params-file", kParams + "controller_flight.yaml"});
  loop.estimator = start("curvetrack-estimator", {"--ns", "/uav1", "--params-file", kParams + "estimator.yaml"});
  return loop;
}

// Its 6-DOF sim (the HIL airframe, the training episodes' set-up) with extra arguments.
std::unique_ptr<ChildProcess> flight_training_sim(std::vector<std::string> extra = {})
{
  std::vector<std::string> args{"--ns",          "/uav1",
                                "--params-file", kParams + "airframe_hil.yaml",
                                "--params-file", kParams + "sim_flight_training.yaml"};
  args.insert(args.end(), extra.begin(), extra.end());
  return start("curvetrack-sim", args);
}

}  // namespace

// 1. Planner + sim (fixed_wing, no wind) + estimator + controller flying the default trained policy.
TEST(Flight, FixedWingWithEstimatorTracksTheTrainingPath)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-estimator");
  Observer obs;
  auto plan = planner();
  auto ctrl = controller({"-p", "kind:=irl", "-p", "policy_file:=" + kPolicy});
  auto est = start("curvetrack-estimator", {"--ns", "/uav1", "-p", "use_sim_time:=true", "-p", "publish_mode:=clock"});
  auto sim = start("curvetrack-sim", {"--ns", "/uav1", "-p", "mode:=lockstep", "-p", "model:=fixed_wing", "-p", "duration:=60"});
  const auto rc = sim->wait_for_exit(60s);
  ASSERT_TRUE(rc.has_value()) << sim->describe() << ctrl->describe() << est->describe();
  EXPECT_EQ(*rc, 0) << sim->describe();
  ASSERT_TRUE(obs.wait([&] { return !obs.tracking_.empty() && obs.seconds(obs.tracking_.back().header().stamp()) > 59.0; }, 5s))
      << ctrl->describe() << est->describe();
  std::lock_guard<std::mutex> lock(obs.mutex());
  const auto& last = obs.tracking_.back();
  EXPECT_LT(std::abs(last.y_e()), 5.0) << "after " << obs.seconds(last.header().stamp()) << " s";
  for (const auto& c : obs.commands_) {
    // Only while the estimator initialises (before its first GNSS fix) may the command be safe.
    if (c.controller == "initializing") EXPECT_LT(c.state_stamp, 1.0);
    else EXPECT_FALSE(c.safe) << "safe command at " << c.state_stamp;
    EXPECT_TRUE(c.u_v >= 14.0 && c.u_v <= 24.0 && std::abs(c.u_w) <= 0.6);
  }
  stop(ctrl);
  stop(est);
  stop(plan);
  EXPECT_EQ(ctrl->wait_for_exit(5s), std::optional<int>(0)) << ctrl->describe();
}

// 2. Learner + controller + sim in lockstep: a short training publishes increasing versions and
// the controller flies them.
TEST(Flight, ShortTrainingPublishesVersionsTheControllerApplies)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner");
  Observer obs;
  auto plan = planner();
  auto ctrl = controller();
  auto learner = start("curvetrack-learner", {"-p", "training:=true", "-p", "batch_size:=40", "-p", "max_iterations:=3", "-p",
                                              "episode_duration:=5.0", "-p", "tolerance:=1e-12", "-p", "seed:=3", "-p", "reset_retry:=0.2",
                                              "-p", "probe.episodes:=3", "-p", "probe.duration:=8.0", "-p", "probe.hold:=2.0"});
  // Every version must show in the commands, the first (the probe's) included: the whole flight
  // takes about 2 s, so the observer must have matched before the sim starts it.
  ASSERT_TRUE(obs.wait_for_command_writer(30s)) << ctrl->describe();
  auto sim = kinematic_sim(0.0);
  const auto rc = learner->wait_for_exit(60s);
  ASSERT_TRUE(rc.has_value()) << learner->describe() << ctrl->describe() << sim->describe();
  EXPECT_EQ(*rc, 0) << learner->describe();
  // First the admissibility probe of the initial policy, then the iterations.
  const std::string out = learner->output();
  const auto probe_at = out.find("learner: probe: the initial policy converged from ");
  ASSERT_NE(probe_at, std::string::npos) << out;
  EXPECT_NE(out.find(" of 3 starts", probe_at), std::string::npos) << out;
  EXPECT_LT(probe_at, out.find("iteration 1 version 2")) << out;
  EXPECT_NE(out.find("iteration 3 version 4"), std::string::npos) << out;
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().policy_version == 4; }, 10s)) << ctrl->describe();
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    std::uint32_t last = 0;
    std::set<std::uint32_t> seen;
    for (const auto& c : obs.commands_) {
      EXPECT_GE(c.policy_version, last) << "versions go back";
      last = c.policy_version;
      seen.insert(c.policy_version);
    }
    std::string versions;
    for (std::uint32_t v : seen) versions += " " + std::to_string(v);
    EXPECT_TRUE(seen.count(1) && seen.count(2) && seen.count(3) && seen.count(4)) << "versions flown:" << versions;
    std::set<std::uint32_t> episodes;
    for (const auto& c : obs.commands_) episodes.insert(c.episode);
    EXPECT_GE(episodes.size(), 2u) << learner->output() << ctrl->output() << sim->output() << sim->errors();  // the learner reset the vehicle
    ASSERT_FALSE(obs.status_.empty());
    EXPECT_EQ(obs.status_.back().iteration(), 3u);
  }
  stop(sim);
  stop(ctrl);
  stop(plan);
}

// With fixed_starts the learner restarts the starts only once the controller flies the new version,
// and learns only from episodes begun under it: a single-vehicle lockstep training is reproducible.
TEST(Flight, LockstepTrainingWithFixedStartsIsReproducible)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner");
  const std::string dir = curvetrack::test::make_temp_dir("reproducible-training");
  auto train = [&](const std::string& name) {
    const std::string policy = dir + "/" + name + ".yaml";
    auto plan = planner();
    auto ctrl = controller();
    auto learner = start("curvetrack-learner", {"-p", "training:=true", "-p", "fixed_starts:=true", "-p", "batch_size:=40", "-p",
                                                "max_iterations:=3", "-p", "episode_duration:=4.0", "-p", "tolerance:=1e-12", "-p",
                                                "seed:=5", "-p", "reset_retry:=0.2", "-p", "probe.episodes:=2", "-p",
                                                "probe.duration:=6.0", "-p", "probe.hold:=2.0", "-p", "output_policy:=" + policy});
    auto sim = kinematic_sim(0.0);
    const auto rc = learner->wait_for_exit(60s);
    EXPECT_EQ(rc, std::optional<int>(0)) << learner->describe() << ctrl->describe() << sim->describe();
    stop(sim);
    stop(ctrl);
    stop(plan);
    std::ifstream in(policy);
    std::string line, weights;
    while (std::getline(in, line))
      if (line.rfind("weights:", 0) == 0) weights = line;
    return weights;
  };
  const std::string a = train("a"), b = train("b");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "two trainings with the same settings learnt different weights";
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// Fleet training (deploy/params/learner_training.yaml's fixed starts): N vehicles step together in
// one lockstep sim, one controller process serves them all (one command topic per vehicle), one
// learner learns from all. The vehicles fly the sequence of starts one vehicle would fly, and the
// learner takes the samples in episode order: the weights are a single vehicle's, run after run.
struct FleetRun {
  std::string weights;
  std::string comment;  // the policy file's first line: iterations, converged or not
  std::string learner_output;
};

FleetRun train_fleet(const std::string& dir, const std::string& name, int vehicles,
                     std::vector<std::unique_ptr<Observer>>* observers = nullptr)
{
  std::string list;
  std::vector<std::string> names;
  for (int i = 1; i <= vehicles; ++i) {
    names.push_back("/uav" + std::to_string(i));
    list += (i > 1 ? ", " : "") + names.back();
  }
  const std::string policy = dir + "/" + name + ".yaml";
  std::vector<std::unique_ptr<ChildProcess>> planners;
  planners.reserve(names.size());
  for (const std::string& ns : names)
    planners.push_back(start("curvetrack-planner", {"--ns", ns, "-p", "path_file:=" + kTrainingPath}));
  auto ctrl = controller({"-p", "vehicles:=[" + list + "]"});
  auto learner = start("curvetrack-learner",
                       {"-p", "training:=true",   "-p", "fixed_starts:=true",       "-p", "vehicles:=[" + list + "]",
                        "-p", "batch_size:=60",   "-p", "max_iterations:=6",        "-p", "episode_duration:=4.0",
                        "-p", "tolerance:=0.2",   "-p", "relative_tolerance:=true", "-p", "seed:=5",
                        "-p", "reset_retry:=0.2", "-p", "probe.episodes:=4",        "-p", "probe.duration:=6.0",
                        "-p", "probe.hold:=2.0",  "-p", "output_policy:=" + policy});
  if (observers) {
    for (auto& o : *observers) {
      EXPECT_TRUE(o->wait_for_command_writer(30s)) << ctrl->describe();
    }
  }
  // A loaded machine must not time a step out (that would change the flight, not just slow it).
  auto sim = kinematic_sim(0.0, {"-p", "vehicles:=[" + list + "]", "-p", "lockstep_timeout:=30.0"});
  const auto rc = learner->wait_for_exit(90s);
  EXPECT_EQ(rc, std::optional<int>(0)) << learner->describe() << ctrl->describe() << sim->describe();
  stop(sim);
  EXPECT_FALSE(std::regex_search(sim->output(), std::regex("lockstep_timeouts: [1-9]"))) << sim->output();
  stop(ctrl);
  for (auto& p : planners) stop(p);
  FleetRun r;
  r.learner_output = learner->output();
  std::ifstream in(policy);
  std::string line;
  while (std::getline(in, line)) {
    if (r.comment.empty()) r.comment = line;
    if (line.rfind("weights:", 0) == 0) r.weights = line;
  }
  return r;
}

TEST(Flight, FleetTrainingConvergesToTheWeightsOfOneVehicleRunAfterRun)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner");
  const std::string dir = curvetrack::test::make_temp_dir("fleet-training");
  const FleetRun one = train_fleet(dir, "one", 1);
  ASSERT_FALSE(one.weights.empty()) << one.learner_output;
  EXPECT_NE(one.comment.find(", converged"), std::string::npos) << one.comment << "\n" << one.learner_output;
  const FleetRun three = train_fleet(dir, "three", 3);
  EXPECT_EQ(three.weights, one.weights) << "three vehicles learnt other weights than one\n" << three.learner_output;
  EXPECT_EQ(three.comment, one.comment);
  const FleetRun again = train_fleet(dir, "three-again", 3);
  EXPECT_EQ(again.weights, three.weights) << "two fleet trainings with the same settings learnt different weights";
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// In one lockstep sim, every vehicle of the fleet flies its own episodes (an episode is one
// vehicle's) and gets its own commands, on its own topics.
TEST(Flight, FleetVehiclesEachGetTheirOwnEpisodesAndCommands)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner");
  const std::string dir = curvetrack::test::make_temp_dir("fleet-episodes");
  std::vector<std::unique_ptr<Observer>> observers;
  for (int i = 1; i <= 3; ++i) observers.push_back(std::make_unique<Observer>("/uav" + std::to_string(i)));
  const FleetRun run = train_fleet(dir, "fleet", 3, &observers);
  ASSERT_FALSE(run.weights.empty()) << run.learner_output;
  std::map<std::uint32_t, std::size_t> owner;  // episode -> vehicle
  for (std::size_t v = 0; v < observers.size(); ++v) {
    std::lock_guard<std::mutex> lock(observers[v]->mutex());
    const auto& commands = observers[v]->commands_;
    ASSERT_GT(commands.size(), 100u) << "vehicle " << v + 1 << " got no commands";
    std::set<std::uint32_t> episodes;
    double last_stamp = -1.0;
    for (const auto& c : commands) {
      if (c.episode != 0) episodes.insert(c.episode);
      EXPECT_GE(c.state_stamp, last_stamp) << "vehicle " << v + 1 << ": commands out of order";
      last_stamp = c.state_stamp;
    }
    // Which vehicle is free for the next episode depends on when each one's controller shows the new
    // version, so the share per vehicle varies with the load; the first round gives each one at least one.
    EXPECT_GE(episodes.size(), 1u) << "vehicle " << v + 1 << " flew no episode";
    for (std::uint32_t e : episodes) {
      auto [it, fresh] = owner.emplace(e, v);
      EXPECT_TRUE(fresh) << "episode " << e << " flown by vehicles " << it->second + 1 << " and " << v + 1;
    }
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// Learning from flight (docs/method.md): the learner trains from the IRL samples the controller
// produces while flying the 6-DOF airframe with the estimator in the loop, each episode in its own
// seeded wind and gusts, on the HIL mission's path and box. Safeguarded improvement: every version
// after the first is a candidate that the learner scores on its own batch. Lockstep with fixed
// starts: the same settings learn the same weights.
TEST(Flight, LearningFromFlightOnTheSixDofIsReproducibleAndStaysInTheBox)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner",
                      "curvetrack-estimator");
  const std::string dir = curvetrack::test::make_temp_dir("flight-learning");
  std::string log;
  auto train = [&](const std::string& name) {
    const std::string policy = dir + "/" + name + ".yaml";
    Observer obs;
    FlightLearningLoop loop = flight_learning_loop();
    auto learner =
        start("curvetrack-learner",
              {"--params-file", kParams + "learner_flight.yaml", "-p", "batch_size:=120", "-p", "max_iterations:=3",
               "-p", "episode_duration:=10.0", "-p", "reset_retry:=0.2", "-p", "probe.episodes:=2", "-p",
               "probe.duration:=12.0", "-p", "probe.hold:=4.0", "-p", "output_policy:=" + policy});
    auto sim = flight_training_sim();
    const auto rc = learner->wait_for_exit(120s);
    EXPECT_EQ(rc, std::optional<int>(0)) << learner->describe() << sim->describe() << loop.describe();
    log = learner->output();
    {
      std::lock_guard<std::mutex> lock(obs.mutex());
      std::uint32_t last = 0;
      std::size_t outside = 0;
      for (const auto& c : obs.commands_) {
        EXPECT_GE(c.policy_version, last) << "versions go back";
        last = c.policy_version;
        if (!(c.u_v >= 10.0 && c.u_v <= 18.0 && std::abs(c.u_w) <= 0.6)) ++outside;
      }
      EXPECT_EQ(outside, 0u) << "commands outside the HIL box";
      EXPECT_GE(last, 3u) << "the controller never flew the learner's versions";
    }
    stop(sim);
    loop.stop_all();
    std::ifstream in(policy);
    std::string line, weights;
    while (std::getline(in, line))
      if (line.rfind("weights:", 0) == 0) weights = line;
    return weights;
  };
  const std::string a = train("a");
  // The first batch's policy is the incumbent; each later one is judged against it.
  EXPECT_NE(log.find("batch of version 1 first (cost"), std::string::npos) << log;
  EXPECT_TRUE(log.find("accepted") != std::string::npos || log.find("refused") != std::string::npos) << log;
  const std::string b = train("b");
  // The same settings learn the same weights, to the last few bits: two runs here differed by
  // ~1e-13 relative (not traced further; the kinematic training above is bit-identical).
  auto numbers = [](const std::string& line) {
    std::vector<double> v;
    std::string text = line.substr(line.find('[') + 1);
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    for (double x; in >> x;) v.push_back(x);
    return v;
  };
  const std::vector<double> wa = numbers(a), wb = numbers(b);
  ASSERT_EQ(wa.size(), 10u) << "trig10 has 10 weights: " << a;
  ASSERT_EQ(wb.size(), 10u) << b;
  for (std::size_t i = 0; i < wa.size(); ++i)
    EXPECT_NEAR(wa[i], wb[i], 1e-9 * (1.0 + std::abs(wa[i])))
        << "weight " << i << " differs between two identical trainings";
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// The ground-station case: the 6-DOF sim with the estimator in realtime (50 Hz wall), the learner at
// its own pace (a batch takes seconds of flight; the loop's period is 20 ms). Each version the learner
// publishes is applied in flight, between two commands of the running episode: the controller never
// stops commanding while a version is learnt, checked, or switched to.
TEST(Flight, RealtimeLearningFromFlightSwitchesVersionsWithoutAGapInCommands)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner",
                      "curvetrack-estimator");
  const std::string dir = curvetrack::test::make_temp_dir("flight-learning-realtime");
  Observer obs;
  FlightLearningLoop loop = flight_learning_loop();
  // Plain improvement: every batch gives a version (the safeguard's refusals would make the number of
  // switches depend on the air). 24 samples of T = 0.5 s: a version every ~12 s of flight.
  auto learner =
      start("curvetrack-learner",
            {"--params-file", kParams + "learner_flight.yaml", "-p", "improvement:=plain", "-p", "batch_size:=24", "-p",
             "max_iterations:=2", "-p", "tolerance:=1e-12", "-p", "episode_duration:=8.0", "-p", "probe.episodes:=0",
             "-p", "reset_retry:=0.5", "-p", "output_policy:=" + dir + "/policy.yaml"});
  ASSERT_TRUE(obs.wait_for_command_writer(30s)) << loop.controller->describe();
  auto sim = flight_training_sim({"-p", "mode:=realtime"});
  const auto rc = learner->wait_for_exit(150s);
  ASSERT_TRUE(rc.has_value()) << learner->describe() << sim->describe() << loop.describe();
  EXPECT_EQ(*rc, 0) << learner->describe();
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().policy_version >= 3; }, 10s))
      << loop.controller->describe();
  // A little flight with the last version, then stop.
  obs.wait([&] { return false; }, 1s);
  stop(sim);
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    std::size_t switches = 0, gaps = 0, outside = 0;
    double worst_gap = 0.0;
    for (std::size_t i = 1; i < obs.commands_.size(); ++i) {
      const auto& a = obs.commands_[i - 1];
      const auto& b = obs.commands_[i];
      EXPECT_GE(b.policy_version, a.policy_version) << "versions go back";
      if (!(b.u_v >= 10.0 && b.u_v <= 18.0 && std::abs(b.u_w) <= 0.6)) ++outside;
      if (b.episode != a.episode) continue;  // a reset: the new episode starts from its own state
      const double gap = b.state_stamp - a.state_stamp;
      worst_gap = std::max(worst_gap, gap);
      // One command per 20 ms state; a few states lost on a loaded machine are not a gap of the design.
      if (gap > 0.1) ++gaps;
      // Version 0 is no policy yet (the safe command until the learner's first, latched, arrives).
      if (a.policy_version >= 1 && b.policy_version != a.policy_version) {
        ++switches;
        EXPECT_LE(gap, 0.1) << "switch to version " << b.policy_version << " at t = " << b.state_stamp
                            << " s: no command for " << gap << " s";
        EXPECT_FALSE(b.safe) << "the switch to version " << b.policy_version << " fell back to the safe command";
      }
    }
    EXPECT_GE(switches, 2u) << "the controller applied fewer than two of the learner's versions mid-episode";
    EXPECT_EQ(gaps, 0u) << "longest time between two commands of one episode: " << worst_gap << " s";
    EXPECT_EQ(outside, 0u) << "commands outside the HIL box";
    EXPECT_GT(obs.commands_.size(), 1000u) << "20 s of flight at 50 Hz at least";
  }
  loop.stop_all();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/policy.yaml"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// 3. Bad policies (NaN weight, wrong size, older version) are rejected and counted; the
// controller keeps flying.
TEST(Flight, BadPoliciesAreRejectedAndCounted)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim");
  Observer obs;
  auto pub = obs.node().create_publisher<curvetrack_msgs::msg::Policy>("/uav1/learning/policy", curvetrack::dds::QosPreset::latched());
  auto plan = planner();
  auto ctrl = controller();
  auto sim = kinematic_sim(0.0);
  ASSERT_TRUE(pub->wait_for_subscribers(1, 20s));
  ASSERT_TRUE(obs.wait([&] { return obs.commands_.size() > 50; }, 20s)) << ctrl->describe() << sim->describe();
  auto policy = [](std::uint32_t version, std::vector<double> w) {
    curvetrack_msgs::msg::Policy p;
    p.version(version);
    p.basis("trig9");
    p.basis_params({50.0});
    p.weights(std::move(w));
    p.q(std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1});
    p.r(std::array<double, 4>{1, 0, 0, 1});
    return p;
  };
  const std::vector<double> good{20, 20, 5, 40, 0, 30, 0, 0, 0};
  pub->publish(policy(5, good));
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().policy_version == 5; }, 10s));
  std::vector<double> nan = good;
  nan[2] = std::nan("");
  pub->publish(policy(6, nan));
  pub->publish(policy(7, {1, 2, 3}));
  pub->publish(policy(3, good));
  // The NaN weight is refused by the rules of the subscription (dds/sample_rules.hpp), the other
  // two by the controller's own checks.
  ASSERT_TRUE(obs.wait(
      [&] {
        return obs.counter("controller", "rejected_policies") >= 2 &&
               obs.counter("controller", "rejected_samples:/uav1/learning/policy") >= 1;
      },
      10s))
      << ctrl->describe();
  std::size_t before = 0;
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    EXPECT_EQ(obs.counter("controller", "rejected_policies"), 2);
    EXPECT_EQ(obs.counter("controller", "rejected_samples:/uav1/learning/policy"), 1);
    before = obs.commands_.size();
  }
  ASSERT_TRUE(obs.wait([&] { return obs.commands_.size() > before + 100; }, 10s));  // keeps flying
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    EXPECT_EQ(obs.commands_.back().policy_version, 5u);
    EXPECT_FALSE(obs.commands_.back().safe);
  }
  EXPECT_NE(ctrl->errors().find("/uav1/learning/policy sample rejected: weights[2]: non-finite value nan"),
            std::string::npos)
      << ctrl->errors();
  EXPECT_NE(ctrl->errors().find("wrong size"), std::string::npos) << ctrl->errors();
  EXPECT_NE(ctrl->errors().find("not newer"), std::string::npos) << ctrl->errors();
  stop(sim);
  stop(ctrl);
  stop(plan);
}

// 4. Kill the learner mid-training: the controller keeps its last policy; a restarted learner
// resumes at the checkpointed iteration.
TEST(Flight, LearnerRestartResumesFromItsCheckpoint)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner");
  const std::string dir = curvetrack::test::make_temp_dir("learner-restart");
  const std::string ckpt = dir + "/checkpoint.yaml";
  // UDP only, as the learner is SIGKILLed (see the estimator-loss test).
  const std::string udp = kSource + "/deploy/profiles/localhost_udp.xml";
  const std::vector<std::string> learner_args{"-p", "training:=true", "-p", "batch_size:=40", "-p", "max_iterations:=50", "-p",
                                              "episode_duration:=5.0", "-p", "tolerance:=1e-12", "-p", "reset_retry:=0.2", "-p",
                                              "checkpoint_file:=" + ckpt, "--dds-profile", udp};
  Observer obs;
  auto plan = planner({"--dds-profile", udp});
  auto ctrl = controller({"--dds-profile", udp});
  auto learner = start("curvetrack-learner", learner_args);
  auto sim = kinematic_sim(0.0, {"--dds-profile", udp});
  ASSERT_TRUE(learner->wait_for_output("iteration 2 version 3", 40s)) << learner->describe() << sim->describe();
  learner->signal(SIGKILL);
  ASSERT_TRUE(learner->wait_for_exit(5s).has_value());
  // The checkpoint on disk is complete (atomic rename) and names the iteration reached.
  std::ifstream in(ckpt);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string ck = text.str();
  ASSERT_TRUE(std::regex_search(ck, m, std::regex("iteration: ([0-9]+)"))) << ck;
  const int iteration = std::stoi(m[1]);
  ASSERT_TRUE(std::regex_search(ck, m, std::regex("version: ([0-9]+)"))) << ck;
  const std::uint32_t version = static_cast<std::uint32_t>(std::stoul(m[1]));
  EXPECT_GE(iteration, 2);
  EXPECT_EQ(version, static_cast<std::uint32_t>(iteration + 1));
  // Without the learner, the controller keeps flying its last policy.
  std::size_t before = 0;
  std::uint32_t flown = 0;
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty(); }, 5s));
  // A policy the learner published just before it died may still be on its way: let the loop run
  // 100 more steps (many DDS round trips) before reading the version the controller settled on.
  std::size_t at_kill = 0;
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    at_kill = obs.commands_.size();
  }
  ASSERT_TRUE(obs.wait([&] { return obs.commands_.size() > at_kill + 100; }, 10s));
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    before = obs.commands_.size();
    flown = obs.commands_.back().policy_version;
  }
  // Checkpointed before published: the checkpoint is the flown version or the one after it.
  EXPECT_TRUE(version == flown || version == flown + 1) << "checkpoint " << version << ", flown " << flown;
  ASSERT_TRUE(obs.wait([&] { return obs.commands_.size() > before + 200; }, 10s));
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    for (std::size_t i = before; i < obs.commands_.size(); ++i) EXPECT_EQ(obs.commands_[i].policy_version, flown);
    EXPECT_FALSE(obs.commands_.back().safe);
  }
  // Restarted within the killed participant's lease (5 s), on the ports it had: over UDP the peers
  // reach the new one at once. (On shared memory they could keep writing into the killed learner's
  // port segment, which the new one replaces: docs/deployment.md, "Killed processes".)
  std::this_thread::sleep_for(1s);
  auto again = start("curvetrack-learner", learner_args);
  ASSERT_TRUE(again->wait_for_output("at iteration " + std::to_string(iteration) + ", policy version " + std::to_string(version), 45s))
      << again->describe();
  EXPECT_NE(again->output().find("resumed from"), std::string::npos) << again->output();
  ASSERT_TRUE(again->wait_for_output("iteration " + std::to_string(iteration + 1) + " version", 40s)) << again->describe();
  EXPECT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().policy_version >= version + 1; }, 10s));
  stop(again);
  stop(sim);
  stop(ctrl);
  stop(plan);
  std::filesystem::remove_all(dir);
}

// 5. Kill the estimator: the controller switches to its safe command within the timeout.
TEST(Flight, EstimatorLossGivesTheSafeCommandWithinTheTimeout)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-estimator");
  Observer obs;
  auto plan = planner();
  // UDP only: a SIGKILLed process can die holding a Fast DDS shared-memory mutex, which stalls its
  // SHM peers ("Interprocess mutex timeout"); over UDP a crash is just a silent peer.
  const std::string udp = kSource + "/deploy/profiles/localhost_udp.xml";
  auto ctrl = controller({"-p", "kind:=bs", "-p", "state_timeout:=0.5", "--dds-profile", udp});
  auto est = start("curvetrack-estimator", {"--ns", "/uav1", "-p", "use_sim_time:=true", "-p", "publish_mode:=clock", "--dds-profile", udp});
  auto sim = start("curvetrack-sim", {"--ns", "/uav1", "-p", "mode:=lockstep", "-p", "model:=kinematic", "-p", "lockstep_timeout:=0.05",
                                      "--dds-profile", udp});
  ASSERT_TRUE(obs.wait([&] { return obs.commands_.size() > 100; }, 20s)) << ctrl->describe() << est->describe() << sim->describe();
  est->signal(SIGKILL);
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().safe; }, 20s)) << ctrl->describe() << sim->describe();
  {
    std::lock_guard<std::mutex> lock(obs.mutex());
    double last_normal = 0.0, first_safe = -1.0;
    for (const auto& c : obs.commands_) {
      if (c.controller == "initializing") continue;  // the estimator's start-up, before its first fix
      if (!c.safe) last_normal = c.state_stamp;
      else if (first_safe < 0) first_safe = c.state_stamp;
    }
    ASSERT_GE(first_safe, 0.0);
    EXPECT_GT(first_safe - last_normal, 0.5 - 1e-6);
    EXPECT_LT(first_safe - last_normal, 0.5 + 0.1);  // within the timeout plus a few steps
    const auto& c = obs.commands_.back();
    EXPECT_EQ(c.controller, "safe");
    EXPECT_DOUBLE_EQ(c.u_v, 19.0);
    EXPECT_DOUBLE_EQ(c.u_w, 0.0);
  }
  EXPECT_TRUE(obs.wait([&] { return obs.counter("controller", "stale_state") > 0; }, 5s));
  EXPECT_NE(ctrl->errors().find("safe command"), std::string::npos) << ctrl->errors();
  stop(sim);
  stop(ctrl);
  stop(plan);
}

// The controller's safe-mode messages alternate: "state older than ..." when the states stop,
// "state is back" once a usable state ends the safe command, never twice in a row (an estimator
// state marked FAILED is answered with the safe command and does not end it).
TEST(Flight, SafeModeMessagesComeOncePerRoundWhenUnusableStatesComeBetween)
{
  REQUIRE_EXECUTABLES("curvetrack-planner", "curvetrack-controller");
  Observer obs;
  auto plan = planner();
  // Realtime on the wall clock; the test is the estimator.
  auto ctrl = start("curvetrack-controller", {"--ns", "/uav1", "-p", "kind:=bs", "-p", "state_timeout:=0.3"});
  auto state_pub = obs.node().create_publisher<curvetrack_msgs::msg::VehicleState>(
      "/uav1/state", curvetrack::dds::QosPreset::reliable_durable(10));
  ASSERT_TRUE(state_pub->wait_for_subscribers(1, 20s)) << ctrl->describe();
  auto publish_states = [&](std::uint8_t status, int n) {
    for (int i = 0; i < n; ++i) {
      curvetrack_msgs::msg::VehicleState s;
      // The controller's wall clock is the steady clock (one per host).
      const auto now_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch());
      curvetrack::time::to_idl(now_ns.count(), s.header().stamp());
      s.header().frame_id("enu");
      s.x(10.0);
      s.y(5.0);
      s.v(19.0);
      s.status(status);
      state_pub->publish(s);
      std::this_thread::sleep_for(20ms);
    }
  };
  auto commands = [&](bool safe) {
    std::lock_guard<std::mutex> lock(obs.mutex());
    return std::count_if(obs.commands_.begin(), obs.commands_.end(), [&](const auto& c) { return c.safe == safe; });
  };
  for (int round = 0; round < 2; ++round) {
    publish_states(0, 25);  // OK states: tracking
    ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && !obs.commands_.back().safe; }, 20s))
        << ctrl->describe();
    const auto safe_before = commands(true);
    // The states stop: the watchdog's safe command.
    ASSERT_TRUE(obs.wait(
        [&] {
          return std::count_if(obs.commands_.begin(), obs.commands_.end(), [](const auto& c) { return c.safe; }) >
                     safe_before &&
                 obs.commands_.back().controller == "safe";
        },
        20s))
        << ctrl->describe();
    publish_states(3, 10);  // FAILED: answered with the safe command, still safe
    ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && obs.commands_.back().controller == "failed"; }, 20s))
        << ctrl->describe();
  }
  publish_states(0, 10);
  ASSERT_TRUE(obs.wait([&] { return !obs.commands_.empty() && !obs.commands_.back().safe; }, 20s)) << ctrl->describe();
  ctrl->signal(SIGTERM);
  ctrl->wait_for_exit(10s);
  stop(plan);
  // One message each per round: the warning (stderr) when the states stop, the info (stdout) when
  // tracking resumes — not also after the FAILED states, which keep the safe command.
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(ctrl->errors(), "safe command u_v"), 2) << ctrl->describe();
  EXPECT_EQ(count(ctrl->output(), "state is back"), 2) << ctrl->describe();
}
