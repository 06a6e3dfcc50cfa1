// Issue 12 point 2: the paper experiment split over hosts (deploy/run-experiment.sh --hosts netns,
// deploy/experiments/paper/run.py): each flight's onboard loop (sim, estimator, controller) on a
// vehicle network namespace, planner, learner and recorder on a ground one. In lockstep the split
// run learns the same policy and reports the same metrics, byte for byte, as the one-host run.
// Phases 3 and 4 are left out (--no-flight-learning): phase 3's learnt weights differ in the last
// digits between two one-host runs already. Root only; skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/process.hpp"

using curvetrack::test::bin;
using curvetrack::test::ChildProcess;
using namespace std::chrono_literals;

namespace {

const std::string kRunScript = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/experiments/paper/run.py";

std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(SplitExperiment, TheQuickExperimentOnNetnsHostsLearnsAndReportsWhatTheOneHostRunDoes)
{
  if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces";
  if (std::system("command -v ip >/dev/null 2>&1") != 0) GTEST_SKIP() << "needs iproute2 (ip)";
  for (const char* exe : {"curvetrack-planner", "curvetrack-sim", "curvetrack-estimator", "curvetrack-controller",
                          "curvetrack-learner", "curvetrack-recorder", "curvetrack-report"})
    if (::access(bin(exe).c_str(), X_OK) != 0) GTEST_SKIP() << exe << " is not built";
  const std::string one = curvetrack::test::make_temp_dir("experiment-one");
  const std::string split = curvetrack::test::make_temp_dir("experiment-split");
  for (const auto& [out, hosts] : {std::pair{one, "local"}, std::pair{split, "netns"}}) {
    ChildProcess run(
        {"/usr/bin/env", "python3", kRunScript, "--quick", "--no-flight-learning", "--hosts", hosts, "--out", out},
        {{"CURVETRACK_BIN_DIR", CURVETRACK_BIN_DIR}});
    const auto rc = run.wait_for_exit(240s);
    ASSERT_EQ(rc, std::optional<int>(0)) << hosts << "\n" << run.describe();
  }
  // The split run's launch files put the loop on the vehicle, and the launcher made its namespaces.
  const std::string flight = read_file(split + "/launch/phase2_irl.yaml");
  EXPECT_NE(flight.find("netns_setup"), std::string::npos) << flight;
  EXPECT_NE(read_file(split + "/logs/phase2_irl.log").find("[sim@vehicle] "), std::string::npos);
  EXPECT_NE(read_file(split + "/logs/phase1_training.log").find("[learner@ground] "), std::string::npos);

  const std::string policy = read_file(one + "/trained_policy.yaml");
  ASSERT_FALSE(policy.empty());
  EXPECT_EQ(read_file(split + "/trained_policy.yaml"), policy) << "phase 1 learnt another policy split";
  const std::string metrics = read_file(one + "/report/metrics.csv");
  ASSERT_FALSE(metrics.empty());
  EXPECT_EQ(read_file(split + "/report/metrics.csv"), metrics) << "phase 2's flights differ split";
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(split);
}
