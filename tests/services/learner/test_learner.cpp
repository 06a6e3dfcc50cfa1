// The learner's logic without DDS: on-policy batches, versions, checkpoints, episode orchestration.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "config/parameter_set.hpp"
#include "control/irl_controller.hpp"
#include "core/input_error.hpp"
#include "learner/admissibility_probe.hpp"
#include "learner/checkpoint.hpp"
#include "learner/episode_scheduler.hpp"
#include "learner/learner.hpp"
#include "learner_test_support.hpp"
#include "learning/closed_loop.hpp"
#include "path/path_file.hpp"
#include "support/process.hpp"
#include "time/time_point.hpp"

using namespace curvetrack;
using namespace curvetrack::test;
namespace msg = curvetrack_msgs::msg;

TEST(PolicyLearner, StartsWithTheLqrPolicyAsVersionOne)
{
  learner::PolicyLearner l(small_params());
  l.start(19.0, InputBox{});
  EXPECT_EQ(l.version(), 1u);
  EXPECT_EQ(l.iteration(), 0);
  EXPECT_EQ(l.weights().size(), 9);
  const msg::Policy p = l.policy_message();
  EXPECT_EQ(p.version(), 1u);
  EXPECT_EQ(p.basis(), "trig9");
  EXPECT_EQ(p.weights().size(), 9u);
  EXPECT_DOUBLE_EQ(p.q()[4], 1.0);
  EXPECT_DOUBLE_EQ(p.r()[3], 1.0);
}

TEST(PolicyLearner, AFullOnPolicyBatchGivesTheNextVersion)
{
  learner::PolicyLearner l(small_params());
  l.start(19.0, InputBox{});
  const Eigen::VectorXd W0 = l.weights();
  for (const auto& s : fly_samples(l, 6, 3)) l.add_sample(s);
  ASSERT_TRUE(l.batch_ready());
  const learner::UpdateOutcome o = l.update();
  ASSERT_TRUE(o.accepted) << o.reason;
  EXPECT_EQ(l.iteration(), 1);
  EXPECT_EQ(l.version(), 2u);
  EXPECT_GT(o.condition, 0.0);
  EXPECT_NEAR(o.delta, (l.weights() - W0).norm(), 1e-12);
  // Samples of the old version are dropped from now on.
  const auto old = fly_samples(l, 1, 4);  // flown with the new version: accepted
  learner::FlightSample stale = old.front();
  stale.irl.policy_version = 1;
  const auto dropped = l.samples_dropped();
  EXPECT_FALSE(l.add_sample(stale));
  EXPECT_EQ(l.samples_dropped(), dropped + 1);
  EXPECT_TRUE(l.add_sample(old.front()));
}

TEST(PolicyLearner, SamplesOutsideTheCompactSetAreCut)
{
  learner::PolicyLearner l(small_params());
  l.start(19.0, InputBox{});
  learner::FlightSample s = fly_samples(l, 1, 1).front();
  s.irl.e_end[1] = 301.0;
  EXPECT_FALSE(l.add_sample(s));
  s.irl.e_end[1] = 0.0;
  s.irl.interval = 0.0;
  EXPECT_FALSE(l.add_sample(s));
  EXPECT_EQ(l.batch_fill(), 0u);
}

TEST(PolicyLearner, StopsAtMaxIterationsAndTheGradientRuleWorksToo)
{
  learner::LearnerParams p = small_params();
  p.rule = learning::UpdateRule::gradient;
  p.max_iterations = 2;
  p.batch_size = 30;
  learner::PolicyLearner l(p);
  l.start(19.0, InputBox{});
  for (int k = 0; k < 2; ++k) {
    for (const auto& s : fly_samples(l, 4, 10 + k)) l.add_sample(s);
    ASSERT_TRUE(l.batch_ready());
    ASSERT_TRUE(l.update().accepted);
  }
  EXPECT_TRUE(l.done());
  EXPECT_EQ(l.version(), 3u);
  EXPECT_FALSE(l.add_sample(fly_samples(l, 1, 20).front()));  // finished: nothing more is taken
}

TEST(Checkpoint, RoundTripsAtomicallyAndResumesAtTheSameIteration)
{
  const std::string dir = test::make_temp_dir("learner-ckpt");
  const std::string file = dir + "/ckpt.yaml";
  learner::PolicyLearner l(small_params());
  l.start(19.0, InputBox{});
  for (const auto& s : fly_samples(l, 6, 3)) l.add_sample(s);
  ASSERT_TRUE(l.update().accepted);
  learner::save_checkpoint(l.checkpoint(17), file);
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "ckpt.yaml");  // no temp left
  const auto c = learner::load_checkpoint(file);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->iteration, 1);
  EXPECT_EQ(c->version, 2u);
  EXPECT_EQ(c->next_episode, 17u);
  EXPECT_TRUE(c->weights.isApprox(l.weights(), 1e-15));
  learner::PolicyLearner resumed(small_params());
  resumed.start(19.0, InputBox{}, c);
  EXPECT_EQ(resumed.iteration(), 1);
  EXPECT_EQ(resumed.version(), 2u);
  EXPECT_TRUE(resumed.weights().isApprox(l.weights(), 1e-15));
  EXPECT_FALSE(learner::load_checkpoint(dir + "/none.yaml").has_value());
  std::ofstream(dir + "/bad.yaml") << "iteration: [1\n";
  EXPECT_THROW(learner::load_checkpoint(dir + "/bad.yaml"), InputError);
  std::ofstream(dir + "/partial.yaml") << "iteration: 3\n";
  EXPECT_THROW(learner::load_checkpoint(dir + "/partial.yaml"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, OfAnotherBasisIsRefused)
{
  learner::Checkpoint c;
  c.basis = "paper9";
  c.weights = Eigen::VectorXd::Ones(9);
  learner::PolicyLearner l(small_params());
  EXPECT_THROW(l.start(19.0, InputBox{}, c), std::invalid_argument);
}

TEST(EpisodeScheduler, ResetsAreSeededAcknowledgedAndEnded)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  learner::EpisodeScheduler a(learning::StartBox{}, 5.0, 300.0, 42, 1.0);
  learner::EpisodeScheduler b(learning::StartBox{}, 5.0, 300.0, 42, 1.0);
  EXPECT_TRUE(a.due(t0).empty());  // no path yet
  ASSERT_EQ(a.set_path("/uav1", path_message()), "");
  ASSERT_EQ(b.set_path("/uav1", path_message()), "");
  const auto first = a.due(t0);
  ASSERT_EQ(first.size(), 1u);
  const msg::SimCommand& c = first.front();
  EXPECT_EQ(c.kind(), msg::SimCommand_Constants::KIND_RESET_FRENET);
  EXPECT_EQ(c.vehicle(), "/uav1");
  EXPECT_EQ(c.episode(), 1u);
  EXPECT_EQ(c.path_id(), 1u);
  EXPECT_LE(std::abs(c.x_e()), 50.0);
  EXPECT_LE(std::abs(c.y_e()), 50.0);
  EXPECT_LE(std::abs(c.psi_e()), M_PI);
  const auto same = b.due(t0);
  EXPECT_DOUBLE_EQ(same.front().y_e(), c.y_e());  // reproducible from the seed
  EXPECT_DOUBLE_EQ(same.front().s0(), c.s0());
  EXPECT_TRUE(a.due(t0 + std::chrono::milliseconds(500)).empty());
  const auto retry = a.due(t0 + std::chrono::milliseconds(1500));  // not acknowledged: sent again
  ASSERT_EQ(retry.size(), 1u);
  EXPECT_EQ(retry.front().episode(), 1u);
  msg::EpisodeStart ack;
  ack.vehicle("/uav1");
  ack.episode(1);
  time::to_idl(time::seconds_to_nanoseconds(10.0), ack.header().stamp());
  a.on_episode_start(ack);
  EXPECT_EQ(a.active_episode("/uav1"), 1u);
  EXPECT_TRUE(a.due(t0 + std::chrono::seconds(5)).empty());
  learning::IrlSample s;
  s.interval = 0.1;
  EXPECT_FALSE(a.on_sample("/uav1", flight_sample(s, 1, 12.0)));
  EXPECT_FALSE(a.on_sample("/uav1", flight_sample(s, 0, 16.0)));  // another episode's sample
  EXPECT_TRUE(a.on_sample("/uav1", flight_sample(s, 1, 15.0)));   // duration reached
  const auto next = a.due(t0 + std::chrono::seconds(6));
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next.front().episode(), 2u);
  ack.episode(2);
  time::to_idl(time::seconds_to_nanoseconds(15.02), ack.header().stamp());
  a.on_episode_start(ack);
  s.e_end = Eigen::Vector3d(0.0, -350.0, 0.0);
  EXPECT_TRUE(a.on_sample("/uav1", flight_sample(s, 2, 15.5)));  // left the compact set: cut
  EXPECT_EQ(a.episodes_cut(), 1u);
  EXPECT_EQ(a.next_episode(), 3u);
}

TEST(EpisodeScheduler, FixedStartsRepeatTheSequence)
{
  using Clock = std::chrono::steady_clock;
  learner::EpisodeScheduler a(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  ASSERT_EQ(a.set_path("/uav1", path_message()), "");
  const auto first = a.due(Clock::now());
  ASSERT_EQ(first.size(), 1u);
  a.restart_starts();
  const auto again = a.due(Clock::now());
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again.front().episode(), 2u);  // a new episode ...
  EXPECT_DOUBLE_EQ(again.front().s0(), first.front().s0());  // ... from the same start
  EXPECT_DOUBLE_EQ(again.front().psi_e(), first.front().psi_e());
}

TEST(PolicyLearner, RelativeToleranceIsScaleFree)
{
  learner::LearnerParams p = small_params();
  p.relative_tolerance = true;
  p.tolerance = 10.0;  // any step smaller than 10 ||W||: converged after one update
  learner::PolicyLearner l(p);
  l.start(19.0, InputBox{});
  for (const auto& s : fly_samples(l, 6, 3)) l.add_sample(s);
  ASSERT_TRUE(l.update().accepted);
  EXPECT_TRUE(l.converged());
  EXPECT_TRUE(l.done());
}

namespace {

// A probe sample of `episode` over [t - 0.1, t] with y_e going from y0 to y1 (x_e = 0).
learner::FlightSample probe_sample(std::uint32_t episode, double t, double y0, double y1, double x = 0.0)
{
  learning::IrlSample s;
  s.policy_version = 1;
  s.e_start = Eigen::Vector3d(x, y0, 0.0);
  s.e_end = Eigen::Vector3d(x, y1, 0.0);
  s.interval = 0.1;
  return flight_sample(s, episode, t);
}

learner::ProbeSettings probe_settings(int episodes)
{
  learner::ProbeSettings p;
  p.episodes = episodes;
  p.duration = 40.0;
  p.y_tolerance = 2.0;
  p.hold = 10.0;
  return p;
}

}  // namespace

TEST(AdmissibilityProbe, ClassifiesConvergedCrossingAndCutEpisodes)
{
  learner::AdmissibilityProbe probe(probe_settings(3));
  // Episode 1: from 40 m off, within 2 m after 20 s, and stays there: converged.
  for (int k = 1; k <= 400; ++k) {
    const double t = 0.1 * k, y = std::max(0.5, 40.0 - 2.0 * t);
    probe.add("/uav1", probe_sample(1, t, y, y));
  }
  probe.finish("/uav1", 1, false);
  // Episode 2: crosses the path at 20 s but is 3 m off again 5 s before the end: not converged.
  for (int k = 1; k <= 400; ++k) {
    const double t = 0.1 * k, y = (k >= 340 && k <= 360) ? 3.0 : std::max(0.5, 40.0 - 2.0 * t);
    probe.add("/uav2", probe_sample(2, t, y, y));
  }
  probe.finish("/uav2", 2, false);
  EXPECT_FALSE(probe.done());
  // Episode 3: leaves the compact set and is cut.
  for (int k = 1; k <= 50; ++k) probe.add("/uav1", probe_sample(3, 0.1 * k, 10.0, 10.0, 10.0 * k));
  probe.finish("/uav1", 3, true);
  ASSERT_TRUE(probe.done());
  EXPECT_EQ(probe.result().probed, 3);
  EXPECT_EQ(probe.result().converged, 1);
  EXPECT_EQ(probe.result().bounded, 2);
  EXPECT_NEAR(probe.result().fraction_converged(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(probe.result().describe(), "converged from 1 of 3 starts (33 %), 2 of 3 bounded");
}

TEST(AdmissibilityProbe, IgnoresLateSamplesEmptyEpisodesAndEpisodesAfterTheLast)
{
  learner::AdmissibilityProbe probe(probe_settings(1));
  probe.finish("/uav1", 7, false);  // no samples: not counted
  EXPECT_EQ(probe.result().probed, 0);
  for (int k = 1; k <= 400; ++k) probe.add("/uav1", probe_sample(1, 0.1 * k, 0.5, 0.5));
  probe.finish("/uav1", 1, false);
  probe.add("/uav1", probe_sample(1, 40.1, 50.0, 50.0));  // after its end: ignored
  probe.finish("/uav1", 1, false);                        // twice: counted once
  for (int k = 1; k <= 400; ++k) probe.add("/uav1", probe_sample(2, 0.1 * k, 0.5, 0.5));
  probe.finish("/uav1", 2, false);  // beyond probe.episodes
  EXPECT_EQ(probe.result().probed, 1);
  EXPECT_EQ(probe.result().converged, 1);
}

TEST(AdmissibilityProbe, AnEpisodeShorterThanTheHoldDoesNotConvergeAndNonFiniteErrorsAreUnbounded)
{
  learner::AdmissibilityProbe probe(probe_settings(2));
  for (int k = 1; k <= 50; ++k) probe.add("/uav1", probe_sample(1, 0.1 * k, 0.5, 0.5));  // 5 s < hold
  probe.finish("/uav1", 1, false);
  for (int k = 1; k <= 400; ++k) probe.add("/uav1", probe_sample(2, 0.1 * k, 0.5, k == 200 ? NAN : 0.5));
  probe.finish("/uav1", 2, false);
  EXPECT_EQ(probe.result().converged, 0);
  EXPECT_EQ(probe.result().bounded, 1);
}

TEST(AdmissibilityProbe, SettingsAreValidated)
{
  auto bad = [](auto change) {
    learner::ProbeSettings p = probe_settings(1);
    change(p);
    return p;
  };
  EXPECT_THROW(learner::AdmissibilityProbe(bad([](auto& p) { p.episodes = -1; })), std::invalid_argument);
  EXPECT_THROW(learner::AdmissibilityProbe(bad([](auto& p) { p.hold = 40.0; })), std::invalid_argument);
  EXPECT_THROW(learner::AdmissibilityProbe(bad([](auto& p) { p.y_tolerance = 0.0; })), std::invalid_argument);
  EXPECT_THROW(learner::AdmissibilityProbe(bad([](auto& p) { p.duration = NAN; })), std::invalid_argument);
  EXPECT_NO_THROW(learner::AdmissibilityProbe(bad([](auto& p) { p.episodes = 0; })));
}

// The schema takes its defaults from the struct, and from() must read each key back into its own
// field: a parameter set with nothing set gives the struct's defaults, field for field.
TEST(LearnerParams, AnEmptyParameterSetGivesTheStructsDefaults)
{
  const learner::LearnerParams d;
  const learner::LearnerParams l = learner::LearnerParams::from(config::ParameterSet(learner::LearnerParams::schema()));
  EXPECT_EQ(l.vehicles, d.vehicles);
  EXPECT_EQ(l.basis, d.basis);
  EXPECT_EQ(l.basis_params, d.basis_params);
  EXPECT_EQ(l.initial_policy_file, d.initial_policy_file);
  EXPECT_EQ(l.rule, d.rule);
  EXPECT_EQ(l.gradient.alpha, d.gradient.alpha);
  EXPECT_EQ(l.gradient.passes, d.gradient.passes);
  EXPECT_EQ(l.least_squares.max_condition, d.least_squares.max_condition);
  EXPECT_EQ(l.least_squares.min_samples_per_weight, d.least_squares.min_samples_per_weight);
  EXPECT_EQ(l.least_squares.ridge, d.least_squares.ridge);
  EXPECT_EQ(l.least_squares.rho_scale, d.least_squares.rho_scale);
  EXPECT_EQ(l.batch_size, d.batch_size);
  EXPECT_EQ(l.max_iterations, d.max_iterations);
  EXPECT_EQ(l.tolerance, d.tolerance);
  EXPECT_EQ(l.relative_tolerance, d.relative_tolerance);
  EXPECT_EQ(l.fixed_starts, d.fixed_starts);
  EXPECT_EQ(l.max_refused, d.max_refused);
  EXPECT_EQ(l.q_diag, d.q_diag);
  EXPECT_EQ(l.r_diag, d.r_diag);
  EXPECT_EQ(l.output_policy, d.output_policy);
  EXPECT_EQ(l.checkpoint_file, d.checkpoint_file);
  EXPECT_EQ(l.resume, d.resume);
  EXPECT_EQ(l.training, d.training);
  EXPECT_EQ(l.episode_duration, d.episode_duration);
  EXPECT_EQ(l.cut_radius, d.cut_radius);
  EXPECT_EQ(l.starts.x_e, d.starts.x_e);
  EXPECT_EQ(l.starts.y_e, d.starts.y_e);
  EXPECT_EQ(l.starts.psi_e, d.starts.psi_e);
  EXPECT_EQ(l.seed, d.seed);
  EXPECT_EQ(l.reset_retry, d.reset_retry);
  EXPECT_EQ(l.exit_when_done, d.exit_when_done);
  EXPECT_EQ(l.probe.episodes, d.probe.episodes);
  EXPECT_EQ(l.probe.duration, d.probe.duration);
  EXPECT_EQ(l.probe.y_tolerance, d.probe.y_tolerance);
  EXPECT_EQ(l.probe.hold, d.probe.hold);
  EXPECT_EQ(l.safeguarded, d.safeguarded);
  EXPECT_EQ(l.safeguard.initial_step, d.safeguard.initial_step);
  EXPECT_EQ(l.safeguard.min_step, d.safeguard.min_step);
  EXPECT_EQ(l.safeguard.tracking_tolerance, d.safeguard.tracking_tolerance);
  EXPECT_EQ(l.safeguard.region.x_e, d.safeguard.region.x_e);
  EXPECT_EQ(l.safeguard.region.y_e, d.safeguard.region.y_e);
  EXPECT_EQ(l.safeguard.region.psi_e, d.safeguard.region.psi_e);
  EXPECT_EQ(l.episode_air.has_value(), d.episode_air.has_value());
}

TEST(LearnerParams, ProbeKeysAreReadAndAHoldNotShorterThanTheEpisodeIsRefusedByName)
{
  config::ParameterSet p(learner::LearnerParams::schema());
  const config::Origin o{"learner.yaml", 7};
  const learner::LearnerParams d = learner::LearnerParams::from(p);
  EXPECT_EQ(d.probe.episodes, learner::ProbeSettings{}.episodes);
  EXPECT_DOUBLE_EQ(d.probe.cut_radius, d.cut_radius);
  p.set("probe.episodes", std::int64_t{4}, o);
  p.set("probe.duration", 30.0, o);
  p.set("cut_radius", 200.0, o);
  const learner::LearnerParams l = learner::LearnerParams::from(p);
  EXPECT_EQ(l.probe.episodes, 4);
  EXPECT_DOUBLE_EQ(l.probe.duration, 30.0);
  EXPECT_DOUBLE_EQ(l.probe.cut_radius, 200.0);
  EXPECT_THROW(p.set("probe.episodes", std::int64_t{-1}, o), InputError);
  p.set("probe.hold", 30.0, o);
  try {
    learner::LearnerParams::from(p);
    ADD_FAILURE() << "hold == duration accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probe.hold"), std::string::npos) << e.what();
  }
}

TEST(PolicyLearner, WithFixedStartsAVersionLearnsOnlyFromEpisodesBegunUnderIt)
{
  learner::LearnerParams p = small_params();
  p.fixed_starts = true;
  learner::PolicyLearner l(p);
  l.start(19.0, InputBox{});
  learner::FlightSample s = fly_samples(l, 1, 3).front();  // version 1
  auto in_episode = [&](std::uint32_t version, std::uint32_t episode) {
    learner::FlightSample m = s;
    m.irl.policy_version = version;
    m.episode = episode;
    return m;
  };
  EXPECT_TRUE(l.add_sample(in_episode(1, 3)));
  // Episode 5 was begun (and partly flown) by version 0: its version-1 tail is not learnt from ...
  EXPECT_FALSE(l.add_sample(in_episode(0, 5)));
  EXPECT_FALSE(l.add_sample(in_episode(1, 5)));
  EXPECT_FALSE(l.add_sample(in_episode(1, 4)));
  // ... the next episode is.
  EXPECT_TRUE(l.add_sample(in_episode(1, 6)));
  // Without fixed_starts every on-policy sample counts.
  learner::PolicyLearner free(small_params());
  free.start(19.0, InputBox{});
  EXPECT_FALSE(free.add_sample(in_episode(0, 5)));
  EXPECT_TRUE(free.add_sample(in_episode(1, 5)));
}

TEST(EpisodeScheduler, AHeldSchedulerStartsNoEpisodeButResendsAnUnacknowledgedReset)
{
  using Clock = std::chrono::steady_clock;
  learner::EpisodeScheduler a(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  ASSERT_EQ(a.set_path("/uav1", path_message()), "");
  a.hold(true);
  EXPECT_TRUE(a.due(Clock::now()).empty());
  a.hold(false);
  const auto first = a.due(Clock::now());
  ASSERT_EQ(first.size(), 1u);
  a.hold(true);
  const auto resent = a.due(Clock::now() + std::chrono::seconds(2));  // not acknowledged within reset_retry
  ASSERT_EQ(resent.size(), 1u);
  EXPECT_EQ(resent.front().episode(), first.front().episode());
  a.restart_starts();
  EXPECT_TRUE(a.due(Clock::now() + std::chrono::seconds(4)).empty());
  a.hold(false);
  const auto next = a.due(Clock::now() + std::chrono::seconds(4));
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next.front().episode(), first.front().episode() + 1);
}

TEST(EpisodeScheduler, WithEpisodeAirEachResetFollowsAWindOfItsStartAndRepeatsAfterARestart)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  learner::EpisodeScheduler a(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  learner::EpisodeAir air;
  air.wind_min = 1.0;
  air.wind_max = 3.0;
  air.gusts = 1;
  a.set_air(air);
  ASSERT_EQ(a.set_path("/uav1", path_message()), "");
  const auto first = a.due(t0);
  ASSERT_EQ(first.size(), 2u);
  const msg::SimCommand& wind = first[0];
  EXPECT_EQ(wind.kind(), msg::SimCommand_Constants::KIND_SET_WIND);  // before the reset
  EXPECT_EQ(first[1].kind(), msg::SimCommand_Constants::KIND_RESET_FRENET);
  EXPECT_EQ(wind.vehicle(), "/uav1");
  const double speed = std::hypot(wind.wind_x(), wind.wind_y());
  EXPECT_GE(speed, 1.0);
  EXPECT_LE(speed, 3.0);
  EXPECT_EQ(wind.gusts(), msg::SimCommand_Constants::GUSTS_LIGHT);
  EXPECT_NE(wind.seed(), 0u);
  // Unacknowledged: both are sent again, unchanged.
  const auto retry = a.due(t0 + std::chrono::milliseconds(1500));
  ASSERT_EQ(retry.size(), 2u);
  EXPECT_DOUBLE_EQ(retry[0].wind_x(), wind.wind_x());
  EXPECT_EQ(retry[0].seed(), wind.seed());
  // The next start flies other air; after restart_starts() the first start flies the first air again.
  msg::EpisodeStart ack;
  ack.vehicle("/uav1");
  ack.episode(1);
  time::to_idl(time::seconds_to_nanoseconds(1.0), ack.header().stamp());
  a.on_episode_start(ack);
  learning::IrlSample s;
  s.interval = 0.1;
  ASSERT_TRUE(a.on_sample("/uav1", flight_sample(s, 1, 7.0)));
  const auto second = a.due(t0 + std::chrono::seconds(2));
  ASSERT_EQ(second.size(), 2u);
  EXPECT_NE(second[0].seed(), wind.seed());
  EXPECT_NE(second[0].wind_x(), wind.wind_x());
  a.restart_starts();
  const auto again = a.due(t0 + std::chrono::seconds(3));
  ASSERT_EQ(again.size(), 2u);
  EXPECT_DOUBLE_EQ(again[0].wind_x(), wind.wind_x());
  EXPECT_DOUBLE_EQ(again[0].wind_y(), wind.wind_y());
  EXPECT_EQ(again[0].seed(), wind.seed());
  EXPECT_DOUBLE_EQ(again[1].s0(), first[1].s0());
  // Without air, a reset alone.
  a.set_air(std::nullopt);
  air.gusts = 3;
  EXPECT_THROW(a.set_air(air), std::invalid_argument);
  air.gusts = 0;
  air.wind_min = 4.0;
  EXPECT_THROW(a.set_air(air), std::invalid_argument);
}

namespace {
// A batch flown by the learner's current policy whose costs are scaled: a stand-in for a policy
// that flies worse (factor > 1) or better (< 1) than the fit predicts.
std::vector<learner::FlightSample> scaled(std::vector<learner::FlightSample> batch, double factor)
{
  for (auto& s : batch) s.irl.rho *= factor;
  return batch;
}
}  // namespace

TEST(PolicyLearner, SafeguardedKeepsTheIncumbentUntilACandidateFliesBetter)
{
  learner::LearnerParams params = small_params();
  params.safeguarded = true;
  params.max_iterations = 10;
  learner::PolicyLearner l(params);
  l.start(19.0, InputBox{});
  const Eigen::VectorXd lqr = l.weights();
  for (const auto& s : fly_samples(l, 6, 3)) l.add_sample(s);
  learner::UpdateOutcome o = l.update();
  ASSERT_TRUE(o.accepted) << o.reason;
  ASSERT_TRUE(o.verdict.has_value());
  EXPECT_EQ(*o.verdict, learning::SafeguardVerdict::kFirst);
  EXPECT_DOUBLE_EQ(o.step, 1.0);
  EXPECT_GT(o.score.samples, 0u);
  ASSERT_NE(l.safeguard(), nullptr);
  EXPECT_TRUE(l.safeguard()->incumbent().isApprox(lqr));
  EXPECT_EQ(l.version(), 2u);
  // The candidate's batch costs ten times more: refused, the next candidate is half-way.
  const Eigen::VectorXd candidate = l.weights();
  for (const auto& s : scaled(fly_samples(l, 6, 3), 10.0)) l.add_sample(s);
  o = l.update();
  ASSERT_TRUE(o.accepted) << o.reason;
  EXPECT_EQ(*o.verdict, learning::SafeguardVerdict::kRefused);
  EXPECT_DOUBLE_EQ(o.step, 0.5);
  EXPECT_TRUE(l.weights().isApprox(lqr + 0.5 * (candidate - lqr)));
  // The policy file holds the incumbent, never an untried candidate.
  EXPECT_TRUE(l.policy_file().policy.weights.isApprox(lqr));
  // A checkpoint resumes the safeguard: a resumed learner refuses the same batch the same way.
  const learner::Checkpoint c = l.checkpoint(9);
  ASSERT_TRUE(c.safeguard.has_value());
  const std::string dir = test::make_temp_dir("learner-safeguard");
  learner::save_checkpoint(c, dir + "/ckpt.yaml");
  const auto loaded = learner::load_checkpoint(dir + "/ckpt.yaml");
  ASSERT_TRUE(loaded.has_value() && loaded->safeguard.has_value());
  EXPECT_DOUBLE_EQ(loaded->safeguard->step, 0.5);
  EXPECT_TRUE(loaded->safeguard->incumbent.isApprox(lqr, 1e-15));
  learner::PolicyLearner resumed(params);
  resumed.start(19.0, InputBox{}, loaded);
  const auto batch = scaled(fly_samples(l, 6, 3), 10.0);
  for (const auto& s : batch) {
    l.add_sample(s);
    resumed.add_sample(s);
  }
  const learner::UpdateOutcome a = l.update(), b = resumed.update();
  EXPECT_EQ(*a.verdict, *b.verdict);
  EXPECT_DOUBLE_EQ(a.step, 0.25);
  EXPECT_TRUE(l.weights().isApprox(resumed.weights(), 1e-12));
  std::filesystem::remove_all(dir);
}

TEST(LearnerParams, FlightLearningKeysAreReadAndTheirMisusesAreRefusedByName)
{
  const config::Origin o{"learner_flight.yaml", 3};
  auto refused_naming = [](const config::ParameterSet& p, const std::string& key) {
    try {
      learner::LearnerParams::from(p);
      ADD_FAILURE() << key << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  config::ParameterSet p(learner::LearnerParams::schema());
  EXPECT_FALSE(learner::LearnerParams::from(p).safeguarded);
  EXPECT_FALSE(learner::LearnerParams::from(p).episode_air.has_value());
  p.set("improvement", std::string("safeguarded"), o);
  refused_naming(p, "improvement");  // needs fixed starts
  p.set("fixed_starts", true, o);
  p.set("episode_wind", std::vector<double>{0.0, 3.0}, o);
  p.set("episode_gusts", std::string("light"), o);
  const learner::LearnerParams l = learner::LearnerParams::from(p);
  EXPECT_TRUE(l.safeguarded);
  ASSERT_TRUE(l.episode_air.has_value());
  EXPECT_DOUBLE_EQ(l.episode_air->wind_max, 3.0);
  EXPECT_EQ(l.episode_air->gusts, 1);
  p.set("episode_wind", std::vector<double>{3.0, 1.0}, o);
  refused_naming(p, "episode_wind");
  p.set("episode_wind", std::vector<double>{}, o);
  refused_naming(p, "episode_gusts");  // gusts without wind
}

// Fleet training: with shared starts the n-th episode after a restart flies the n-th start of the
// stream vehicle's own sequence, whichever vehicle is free, so N vehicles fly the starts one would.
TEST(EpisodeScheduler, SharedStartsDealOneVehiclesSequenceToTheFleet)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  learner::EpisodeScheduler alone(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  alone.share_starts("/uav1");
  ASSERT_EQ(alone.set_path("/uav1", path_message()), "");
  std::vector<msg::SimCommand> sequence;
  for (int i = 0; i < 5; ++i) {
    const auto c = alone.due(t0);
    ASSERT_EQ(c.size(), 1u);
    sequence.push_back(c.front());
    alone.restart_starts();  // a restart begins the sequence again ...
  }
  EXPECT_DOUBLE_EQ(sequence[1].s0(), sequence[0].s0());  // ... from its first start
  learner::EpisodeScheduler unshared(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  ASSERT_EQ(unshared.set_path("/uav1", path_message()), "");
  EXPECT_DOUBLE_EQ(unshared.due(t0).front().y_e(), sequence[0].y_e())
      << "one vehicle: its own sequence, as without sharing";

  learner::EpisodeScheduler fleet(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  fleet.share_starts("/uav1");
  ASSERT_EQ(fleet.set_path("/uav2", path_message()), "");
  EXPECT_TRUE(fleet.due(t0).empty()) << "no start before the stream vehicle's path is known";
  ASSERT_EQ(fleet.set_path("/uav1", path_message()), "");
  ASSERT_EQ(fleet.set_path("/uav3", path_message()), "");
  const auto first = fleet.due(t0);
  ASSERT_EQ(first.size(), 3u);  // every vehicle gets its own episode
  learner::EpisodeScheduler reference(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  reference.share_starts("/uav1");
  ASSERT_EQ(reference.set_path("/uav1", path_message()), "");
  std::vector<msg::SimCommand> starts;
  for (int i = 0; i < 4; ++i) {
    const auto c = reference.due(t0);
    starts.push_back(c.front());
    reference.on_sample("/uav1", learner::FlightSample());  // (unacknowledged: ends nothing)
    // End the episode the way the sim and the samples would.
    msg::EpisodeStart ack;
    ack.vehicle("/uav1");
    ack.episode(c.front().episode());
    reference.on_episode_start(ack);
    learner::FlightSample s;
    s.episode = c.front().episode();
    s.end_ns = time::seconds_to_nanoseconds(6.0);
    ASSERT_TRUE(reference.on_sample("/uav1", s));
  }
  std::set<std::string> vehicles;
  for (std::size_t i = 0; i < first.size(); ++i) {
    vehicles.insert(first[i].vehicle());
    EXPECT_EQ(first[i].episode(), i + 1);
    EXPECT_DOUBLE_EQ(first[i].s0(), starts[i].s0()) << "episode " << i + 1;
    EXPECT_DOUBLE_EQ(first[i].x_e(), starts[i].x_e());
    EXPECT_DOUBLE_EQ(first[i].psi_e(), starts[i].psi_e());
  }
  EXPECT_EQ(vehicles.size(), 3u);
  // The vehicle that ends first flies the next start.
  msg::EpisodeStart ack;
  ack.vehicle(first[1].vehicle());
  ack.episode(first[1].episode());
  fleet.on_episode_start(ack);
  EXPECT_TRUE(fleet.in_flight(first[1].episode()));
  learner::FlightSample s;
  s.episode = first[1].episode();
  s.end_ns = time::seconds_to_nanoseconds(6.0);
  ASSERT_TRUE(fleet.on_sample(first[1].vehicle(), s));
  EXPECT_FALSE(fleet.in_flight(first[1].episode()));
  const auto next = fleet.due(t0);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next.front().vehicle(), first[1].vehicle());
  EXPECT_EQ(next.front().episode(), 4u);
  EXPECT_DOUBLE_EQ(next.front().s0(), starts[3].s0());
}

TEST(EpisodeScheduler, SharedStartsHoldVehiclesOneByOneAndRefuseAnotherPath)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  learner::EpisodeScheduler fleet(learning::StartBox{}, 5.0, 300.0, 7, 1.0);
  fleet.share_starts("/uav1");
  fleet.hold(true);
  ASSERT_EQ(fleet.set_path("/uav1", path_message()), "");
  ASSERT_EQ(fleet.set_path("/uav2", path_message()), "");
  EXPECT_TRUE(fleet.due(t0).empty());
  fleet.hold("/uav2", false);
  const auto first = fleet.due(t0);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first.front().vehicle(), "/uav2");
  EXPECT_EQ(first.front().episode(), 1u);
  msg::Path other = path_message(2);
  other.control_points().front().x(other.control_points().front().x() + 10.0);
  const std::string why = fleet.set_path("/uav3", other);
  EXPECT_NE(why.find("differs from /uav1"), std::string::npos) << why;
  fleet.hold(false);
  const auto rest = fleet.due(t0);
  ASSERT_EQ(rest.size(), 1u) << "the vehicle on another path gets no episode";
  EXPECT_EQ(rest.front().vehicle(), "/uav1");
}
