// Issue 6: replaying the IRL samples of a training run into a fresh learner (training off, same
// learning parameters, same initial policy) gives the same learned weights as the live run,
// bit for bit: least squares on the same batches in the same order is the same floating-point
// computation, and the learner fills each batch from the samples in arrival order only. A learner
// with another ridge, fed the same replay, learns other weights (so the comparison can fail).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kSource = CURVETRACK_SOURCE_DIR;
const std::string kTrainingPath = kSource + "/deploy/paths/training.yaml";
constexpr int kIterations = 3;

std::unique_ptr<ChildProcess> start(const std::string& name, std::vector<std::string> args)
{
  args.insert(args.begin(), bin(name));
  return std::make_unique<ChildProcess>(std::move(args));
}

void stop(std::unique_ptr<ChildProcess>& p, int sig = SIGTERM)
{
  if (p && p->running()) {
    p->signal(sig);
    p->wait_for_exit(10s);
  }
}

// The learning parameters every learner of the test shares (a short training: 3 batches of 40).
std::vector<std::string> learning_params(const std::string& output_policy, std::vector<std::string> extra)
{
  std::vector<std::string> args{"-p", "batch_size:=40", "-p", "max_iterations:=" + std::to_string(kIterations), "-p", "tolerance:=1e-12",
                                "-p", "output_policy:=" + output_policy};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

struct LearnedPolicy {
  std::vector<double> weights;
  int iteration = -1;
  std::string text;
};

LearnedPolicy read_policy(const std::string& file)
{
  LearnedPolicy p;
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  p.text = s.str();
  std::smatch m;
  if (std::regex_search(p.text, m, std::regex("\nweights: \\[([^\\]]*)\\]"))) {
    std::stringstream list(m[1].str());
    std::string item;
    // strtod reads back the shortest round-trip text the policy file writes: the exact doubles.
    while (std::getline(list, item, ',')) p.weights.push_back(std::strtod(item.c_str(), nullptr));
  }
  if (std::regex_search(p.text, m, std::regex("\niteration: ([0-9]+)"))) p.iteration = std::stoi(m[1]);
  return p;
}

// The learner's per-iteration lines without the wall-clock parts ("(total N) ... ETA"): iteration,
// version, ||dW|| and the batch size of each update.
std::vector<std::string> iteration_lines(const std::string& output)
{
  std::vector<std::string> out;
  const std::regex line("learner: iteration [0-9]+ version [0-9]+ \\|\\|dW\\|\\| = [^ ]+ samples [0-9]+");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line); it != std::sregex_iterator(); ++it) out.push_back(it->str());
  return out;
}

}  // namespace

TEST(ReplayLearning, ReplayedSamplesGiveTheLiveRunsWeights)
{
  for (const char* name : {"curvetrack-planner", "curvetrack-controller", "curvetrack-sim", "curvetrack-learner", "curvetrack-recorder",
                           "curvetrack-replay"})
    if (::access(bin(name).c_str(), X_OK) != 0) GTEST_SKIP() << name << " is not built";
  const std::string dir = curvetrack::test::make_temp_dir("replay-learning");
  const std::string recording = dir + "/training.mcap";
  const std::string live_policy = dir + "/live.yaml";
  const std::string replayed_policy = dir + "/replayed.yaml";
  const std::string ridge_policy = dir + "/ridge.yaml";

  // 1. Live: the recorder first (its readers must match the controller's sample writer before the
  // first sample: the topic is volatile), then the lockstep loop; the sim starts it last.
  auto recorder = start("curvetrack-recorder", {"-o", recording, "--allow", "/uav1/learning/samples,/uav1/learning/policy"});
  ASSERT_TRUE(recorder->wait_for_output("writing", 20s)) << recorder->describe();
  auto plan = start("curvetrack-planner", {"--ns", "/uav1", "-p", "path_file:=" + kTrainingPath});
  auto ctrl = start("curvetrack-controller", {"--ns", "/uav1", "-p", "use_sim_time:=true", "-p", "kind:=irl"});
  ASSERT_TRUE(recorder->wait_for_output("matched /uav1/learning/samples publishers 1", 20s)) << recorder->describe() << ctrl->describe();
  // No admissibility probe: a learner fed from a recording cannot tell the probe's samples (of the
  // initial version) from the first batch's.
  auto live = start("curvetrack-learner", learning_params(live_policy, {"-p", "training:=true", "-p", "episode_duration:=5.0", "-p",
                                                                       "seed:=3", "-p", "reset_retry:=0.2", "-p", "probe.episodes:=0"}));
  ASSERT_TRUE(live->wait_for_output("starting at iteration 0", 20s)) << live->describe();
  ASSERT_TRUE(recorder->wait_for_output("matched /uav1/learning/policy publishers 1", 20s)) << recorder->describe();
  auto sim = start("curvetrack-sim", {"--ns", "/uav1", "-p", "mode:=lockstep", "-p", "model:=kinematic", "-p", "publish_state:=true", "-p",
                                      "publish_sensors:=false", "-p", "duration:=0.0"});
  const auto live_rc = live->wait_for_exit(60s);
  ASSERT_TRUE(live_rc.has_value()) << live->describe() << ctrl->describe() << sim->describe();
  ASSERT_EQ(*live_rc, 0) << live->describe();
  // No more samples: the controller goes before the replay's learners subscribe.
  stop(sim);
  stop(ctrl);
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait_for_exit(20s), std::optional<int>(0)) << recorder->describe();
  const std::vector<std::string> live_iterations = iteration_lines(live->output());
  ASSERT_EQ(live_iterations.size(), static_cast<std::size_t>(kIterations)) << live->output();

  // 2. Replay: fresh learners, training off (no resets), the same initial policy (LQR for the
  // planner's path, still latched); one with the live parameters, one with another ridge.
  auto replayed = start("curvetrack-learner", learning_params(replayed_policy, {}));
  auto ridge = start("curvetrack-learner", learning_params(ridge_policy, {"-p", "ridge:=1.0"}));
  ASSERT_TRUE(replayed->wait_for_output("starting at iteration 0", 20s)) << replayed->describe();
  ASSERT_TRUE(ridge->wait_for_output("starting at iteration 0", 20s)) << ridge->describe();
  auto replay = start("curvetrack-replay", {recording, "--allow", "/uav1/learning/samples", "--fast", "--wait-subscribers", "2", "-p",
                                            "wait_timeout:=20"});
  const auto replayed_rc = replayed->wait_for_exit(40s);
  ASSERT_TRUE(replayed_rc.has_value()) << replayed->describe() << replay->describe();
  EXPECT_EQ(*replayed_rc, 0) << replayed->describe();
  const auto ridge_rc = ridge->wait_for_exit(20s);
  ASSERT_TRUE(ridge_rc.has_value()) << ridge->describe() << replay->describe();
  EXPECT_EQ(*ridge_rc, 0) << ridge->describe();
  EXPECT_EQ(replay->wait_for_exit(20s), std::optional<int>(0)) << replay->describe();
  stop(plan);

  // 3. The same updates, the same weights, bit for bit.
  const LearnedPolicy a = read_policy(live_policy);
  const LearnedPolicy b = read_policy(replayed_policy);
  const LearnedPolicy c = read_policy(ridge_policy);
  ASSERT_EQ(a.weights.size(), 9u) << a.text;
  ASSERT_EQ(b.weights.size(), 9u) << b.text;
  ASSERT_EQ(c.weights.size(), 9u) << c.text;
  EXPECT_EQ(a.iteration, kIterations) << a.text;
  EXPECT_EQ(b.iteration, a.iteration) << b.text;
  EXPECT_EQ(c.iteration, a.iteration) << c.text;
  EXPECT_EQ(iteration_lines(replayed->output()), live_iterations) << live->output() << replayed->output();
  for (std::size_t i = 0; i < a.weights.size(); ++i) EXPECT_EQ(a.weights[i], b.weights[i]) << "weight " << i << "\n" << a.text << b.text;
  // Another ridge, the same samples: other weights.
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < a.weights.size(); ++i) largest_difference = std::max(largest_difference, std::abs(a.weights[i] - c.weights[i]));
  EXPECT_GT(largest_difference, 1e-6) << a.text << c.text;
  std::cout << "live = replayed after " << a.iteration << " iterations; ridge 1 changes a weight by up to " << largest_difference << std::endl;

  if (!HasFailure()) std::filesystem::remove_all(dir);
}
