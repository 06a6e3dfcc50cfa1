// The learner's supervisor (services/learner/training_supervisor.hpp): its phases, the actions it
// asks for and their order, the stopping rule, aborts, retries and the probe. Time is a fake clock.
#include <gtest/gtest.h>

#include <chrono>
#include <variant>
#include <vector>

#include "learner/training_supervisor.hpp"
#include "learner_test_support.hpp"
#include "time/time_point.hpp"

using namespace curvetrack;
using namespace curvetrack::test;
using learner::TrainingPhase;
using learner::TrainingSupervisor;
namespace msg = curvetrack_msgs::msg;
using namespace std::chrono_literals;

namespace {

struct FakeClock {
  TrainingSupervisor::Clock::time_point t{std::chrono::hours(1)};
  TrainingSupervisor::Now now()
  {
    return [this] { return t; };
  }
};

template <class A>
std::vector<A> all_of(const std::vector<learner::TrainingAction>& actions)
{
  std::vector<A> out;
  for (const auto& a : actions)
    if (const A* x = std::get_if<A>(&a)) out.push_back(*x);
  return out;
}

// The kinds of the actions in order: C checkpoint, P policy, S status, R reset (sim/command),
// B probe report, W waiting note, F final policy file.
std::string kinds(const std::vector<learner::TrainingAction>& actions)
{
  std::string s;
  for (const auto& a : actions) s += "CPSRBWF"[a.index()];
  return s;
}

msg::EpisodeStart ack(std::uint32_t episode, double t_r)
{
  msg::EpisodeStart m;
  m.vehicle("/uav1");
  m.episode(episode);
  time::to_idl(time::seconds_to_nanoseconds(t_r), m.header().stamp());
  return m;
}

learner::FlightSample sample_at(std::uint32_t version, std::uint32_t episode, double stamp)
{
  learning::IrlSample s;
  s.policy_version = version;
  s.interval = 0.1;
  s.e_start = Eigen::Vector3d(0.0, 1.0, 0.0);
  s.e_end = Eigen::Vector3d(0.0, 0.9, 0.0);
  s.rho = 0.1;
  return flight_sample(s, episode, stamp);
}

}  // namespace

TEST(TrainingSupervisor, WaitsForAUsablePathAndSaysSoEveryFiveSeconds)
{
  FakeClock clock;
  TrainingSupervisor sv(small_params(), std::nullopt, std::nullopt, clock.now());
  auto r = sv.tick();
  EXPECT_EQ(kinds(r.actions), "W");
  EXPECT_EQ(std::get<learner::ReportWaiting>(r.actions[0]).waited, 0.0);
  clock.t += 4900ms;
  EXPECT_EQ(kinds(sv.tick().actions), "");
  msg::Path bad = path_message();
  bad.control_points().resize(2);
  EXPECT_NE(sv.on_path("/uav1", bad), "");  // refused: still waiting
  clock.t += 100ms;
  r = sv.tick();
  ASSERT_EQ(kinds(r.actions), "W");
  EXPECT_DOUBLE_EQ(std::get<learner::ReportWaiting>(r.actions[0]).waited, 5.0);
  EXPECT_FALSE(sv.started());
  EXPECT_EQ(sv.phase(), TrainingPhase::kWaiting);
  EXPECT_FALSE(r.stop);
  EXPECT_TRUE(sv.finish().empty());  // nothing to report before the learner started
}

TEST(TrainingSupervisor, TheFirstPathStartsTheLearnerCheckpointFirstThenPolicyThenStatusEverySecond)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.checkpoint_file = "ckpt.yaml";  // written by the node, never by the supervisor
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  ASSERT_EQ(sv.on_path("/uav1", path_message()), "");
  auto r = sv.tick();
  ASSERT_EQ(kinds(r.actions), "CPS");
  EXPECT_EQ(std::get<learner::WriteCheckpoint>(r.actions[0]).file, "ckpt.yaml");
  EXPECT_EQ(std::get<learner::WriteCheckpoint>(r.actions[0]).checkpoint.version, 1u);
  EXPECT_EQ(std::get<learner::PublishPolicy>(r.actions[1]).policy.version(), 1u);
  EXPECT_EQ(std::get<learner::PublishStatus>(r.actions[2]).status.phase(), "collecting");
  EXPECT_EQ(sv.phase(), TrainingPhase::kCollecting);
  clock.t += 999ms;
  EXPECT_EQ(kinds(sv.tick().actions), "");
  clock.t += 1ms;
  EXPECT_EQ(kinds(sv.tick().actions), "S");
  EXPECT_FALSE(sv.tick().abort);
}

TEST(TrainingSupervisor, ACheckpointOfAnotherBasisAbortsWithExitCode2)
{
  learner::Checkpoint c;
  c.basis = "paper9";
  c.weights = Eigen::VectorXd::Ones(9);
  FakeClock clock;
  TrainingSupervisor sv(small_params(), c, std::nullopt, clock.now());
  ASSERT_EQ(sv.on_path("/uav1", path_message()), "");
  const auto r = sv.tick();
  ASSERT_TRUE(r.abort);
  EXPECT_EQ(*r.abort, 2);
  EXPECT_TRUE(r.actions.empty());  // nothing published
  EXPECT_FALSE(sv.started());
}

TEST(TrainingSupervisor, AFullBatchIsCheckpointedBeforeItsVersionIsPublished)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.checkpoint_file = "ckpt.yaml";
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  sv.tick();
  for (const auto& s : fly_samples(sv.learner(), 6, 3)) sv.on_sample("/uav1", s);
  const auto r = sv.tick();
  ASSERT_EQ(kinds(r.actions), "CPS");
  EXPECT_EQ(std::get<learner::WriteCheckpoint>(r.actions[0]).checkpoint.version, 2u);
  EXPECT_EQ(std::get<learner::PublishPolicy>(r.actions[1]).policy.version(), 2u);
  EXPECT_EQ(std::get<learner::PublishStatus>(r.actions[2]).status.phase(), "updating");
  EXPECT_EQ(sv.phase(), TrainingPhase::kCollecting);
  EXPECT_EQ(sv.learner().iteration(), 1);
}

TEST(TrainingSupervisor, ABurstOfQueuedSamplesGivesTheVersionsOfTheSameSamplesOneTickEach)
{
  // One at a time: version 2 from the first samples, version 3 from samples flown with version 2.
  FakeClock clock;
  TrainingSupervisor slow(small_params(), std::nullopt, std::nullopt, clock.now());
  slow.on_path("/uav1", path_message());
  slow.tick();
  const auto first = fly_samples(slow.learner(), 6, 3);
  for (const auto& s : first) {
    slow.on_sample("/uav1", s);
    slow.tick();
  }
  ASSERT_EQ(slow.learner().version(), 2u);
  const auto second = fly_samples(slow.learner(), 6, 4);
  for (const auto& s : second) {
    slow.on_sample("/uav1", s);
    slow.tick();
  }
  ASSERT_EQ(slow.learner().version(), 3u);
  // All queued at once: the first batch is evaluated before the version-2 samples are offered
  // (else they would be dropped as off-policy).
  TrainingSupervisor burst(small_params(), std::nullopt, std::nullopt, clock.now());
  burst.on_path("/uav1", path_message());
  burst.tick();
  for (const auto& s : first) burst.on_sample("/uav1", s);
  for (const auto& s : second) burst.on_sample("/uav1", s);
  const auto r = burst.tick();
  EXPECT_EQ(all_of<learner::PublishPolicy>(r.actions).size(), 2u);
  EXPECT_EQ(burst.learner().version(), 3u);
  EXPECT_EQ(burst.learner().weights(), slow.learner().weights());
  EXPECT_EQ(burst.queued_samples(), 0u);
}

TEST(TrainingSupervisor, MaxIterationsStopsTheRunAndFinishReportsAndWritesThePolicy)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.max_iterations = 2;
  p.output_policy = "final.yaml";
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  sv.tick();
  for (const auto& s : fly_samples(sv.learner(), 6, 3)) sv.on_sample("/uav1", s);
  EXPECT_FALSE(sv.tick().stop);
  for (const auto& s : fly_samples(sv.learner(), 6, 4)) sv.on_sample("/uav1", s);
  const auto r = sv.tick();
  EXPECT_TRUE(r.stop);
  EXPECT_EQ(sv.phase(), TrainingPhase::kStopped);
  EXPECT_EQ(sv.exit_code(), 0);  // max_iterations is no failure
  const auto end = sv.finish();
  ASSERT_EQ(kinds(end), "SF");
  EXPECT_EQ(std::get<learner::PublishStatus>(end[0]).status.phase(), "stopped");
  const auto& f = std::get<learner::WritePolicy>(end[1]);
  EXPECT_EQ(f.file, "final.yaml");
  EXPECT_EQ(f.comment, "curvetrack-learner: least_squares, 2 iterations, not converged");
  EXPECT_EQ(f.policy.iteration, 2);
  EXPECT_FALSE(f.policy.converged);
}

TEST(TrainingSupervisor, ConvergenceEndsInConvergedAndWithoutExitWhenDoneTheLearnerStaysUp)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.tolerance = 1e9;  // the first update converges
  p.exit_when_done = false;
  p.training = true;
  p.probe.episodes = 0;
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  EXPECT_EQ(kinds(sv.tick().actions), "PRS");  // policy, the first episode's reset, status
  sv.on_episode_start(ack(1, 0.0));
  for (const auto& s : fly_samples(sv.learner(), 6, 3)) {
    learner::FlightSample in_episode = s;
    in_episode.episode = 1;
    sv.on_sample("/uav1", in_episode);
  }
  clock.t += 10s;
  const auto r = sv.tick();
  EXPECT_FALSE(r.stop);
  EXPECT_EQ(sv.phase(), TrainingPhase::kConverged);
  EXPECT_TRUE(all_of<learner::SendCommand>(r.actions).empty());  // done: no more episodes
  clock.t += 10s;
  const auto later = sv.tick();
  ASSERT_EQ(kinds(later.actions), "S");
  EXPECT_EQ(std::get<learner::PublishStatus>(later.actions[0]).status.phase(), "converged");
  EXPECT_EQ(std::get<learner::PublishStatus>(sv.finish()[0]).status.phase(), "converged");
}

TEST(TrainingSupervisor, RefusedBatchesInARowStopTheRunAsAFailure)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.max_refused = 2;
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  sv.tick();
  // The same sample over and over: a batch that determines nothing.
  const learner::FlightSample same = fly_samples(sv.learner(), 1, 3).front();
  for (int i = 0; i < p.batch_size; ++i) sv.on_sample("/uav1", same);
  auto r = sv.tick();
  EXPECT_EQ(sv.refused_batches(), 1u);
  EXPECT_FALSE(r.stop);
  EXPECT_EQ(sv.phase(), TrainingPhase::kUpdating);  // a refused batch leaves the phase
  EXPECT_TRUE(all_of<learner::PublishPolicy>(r.actions).empty());
  for (int i = 0; i < p.batch_size; ++i) sv.on_sample("/uav1", same);
  r = sv.tick();
  EXPECT_EQ(sv.refused_batches(), 2u);
  EXPECT_TRUE(r.stop);
  EXPECT_EQ(sv.phase(), TrainingPhase::kStopped);
  EXPECT_EQ(sv.exit_code(), 1);
  EXPECT_EQ(sv.learner().version(), 1u);
  EXPECT_EQ(kinds(sv.finish()), "S");  // no output_policy
}

TEST(TrainingSupervisor, AnUnacknowledgedResetIsSentAgainAfterResetRetry)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.training = true;
  p.probe.episodes = 0;
  p.reset_retry = 2.0;
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  auto resets = all_of<learner::SendCommand>(sv.tick().actions);
  ASSERT_EQ(resets.size(), 1u);
  EXPECT_EQ(resets[0].command.vehicle(), "/uav1");
  EXPECT_EQ(resets[0].command.episode(), 1u);
  clock.t += 1900ms;
  EXPECT_TRUE(all_of<learner::SendCommand>(sv.tick().actions).empty());
  clock.t += 100ms;
  resets = all_of<learner::SendCommand>(sv.tick().actions);
  ASSERT_EQ(resets.size(), 1u);
  EXPECT_EQ(resets[0].command.episode(), 1u);  // the same episode again
  sv.on_episode_start(ack(1, 0.0));
  clock.t += 10s;
  EXPECT_TRUE(all_of<learner::SendCommand>(sv.tick().actions).empty());
}

TEST(TrainingSupervisor, TheProbeFliesFirstIsReportedAndIsNotLearntFrom)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.training = true;
  p.probe.episodes = 1;
  p.probe.duration = 5.0;
  p.probe.hold = 2.0;
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  auto r = sv.tick();
  ASSERT_EQ(kinds(r.actions), "PSRS");
  EXPECT_EQ(std::get<learner::PublishStatus>(r.actions[1]).status.phase(), "probing");
  EXPECT_EQ(sv.phase(), TrainingPhase::kProbing);
  sv.on_episode_start(ack(1, 10.0));
  for (int k = 1; k <= 50; ++k) sv.on_sample("/uav1", sample_at(1, 1, 10.0 + 0.1 * k));  // ends at 15 s
  r = sv.tick();
  const auto reports = all_of<learner::ReportProbe>(r.actions);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].result.probed, 1);
  EXPECT_EQ(reports[0].result.converged, 1);  // |y_e| = 0.9 m < 2 m throughout
  const auto statuses = all_of<learner::PublishStatus>(r.actions);
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses[0].status.phase(), "collecting");
  EXPECT_EQ(sv.phase(), TrainingPhase::kCollecting);
  EXPECT_EQ(sv.learner().batch_fill(), 0u);  // the probe's samples train nothing
  const auto resets = all_of<learner::SendCommand>(r.actions);
  ASSERT_EQ(resets.size(), 1u);
  EXPECT_EQ(resets[0].command.episode(), 2u);  // training proper: its own episodes
  // A late sample of the probe episode is not learnt from either.
  sv.on_sample("/uav1", sample_at(1, 1, 15.1));
  sv.tick();
  EXPECT_EQ(sv.learner().batch_fill(), 0u);
}

TEST(TrainingSupervisor, WithFixedStartsNoEpisodeStartsBeforeTheNewVersionIsSeenFlown)
{
  FakeClock clock;
  learner::LearnerParams p = small_params();
  p.training = true;
  p.fixed_starts = true;
  p.probe.episodes = 0;
  TrainingSupervisor sv(p, std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  EXPECT_EQ(kinds(sv.tick().actions), "PS");  // held: no reset yet
  clock.t += 5s;
  EXPECT_TRUE(all_of<learner::SendCommand>(sv.tick().actions).empty());
  sv.on_sample("/uav1", sample_at(1, 0, 1.0));  // the controller flies version 1 now
  const auto resets = all_of<learner::SendCommand>(sv.tick().actions);
  ASSERT_EQ(resets.size(), 1u);
  EXPECT_EQ(resets[0].command.episode(), 1u);
}

TEST(TrainingSupervisor, AnInterruptedRunReportsStoppedButKeepsItsPhase)
{
  FakeClock clock;
  TrainingSupervisor sv(small_params(), std::nullopt, std::nullopt, clock.now());
  sv.on_path("/uav1", path_message());
  sv.tick();
  const auto end = sv.finish();  // shutdown while collecting
  ASSERT_EQ(kinds(end), "S");
  EXPECT_EQ(std::get<learner::PublishStatus>(end[0]).status.phase(), "stopped");
  EXPECT_EQ(sv.phase(), TrainingPhase::kCollecting);
  EXPECT_STREQ(learner::to_string(TrainingPhase::kProbing), "probing");
}
