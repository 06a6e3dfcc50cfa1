// The onboard controller's logic without DDS: commands only with a path, VTP restarts on episodes,
// policy updates checked, safe command on stale state, IRL samples integrated at the control rate.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <utility>

#include "control/frenet.hpp"
#include "control/irl_controller.hpp"
#include "control/lag_lead.hpp"
#include "controller/controller.hpp"
#include "estimation/vehicle_estimate.hpp"
#include "learning/closed_loop.hpp"
#include "model/kinematic_model.hpp"
#include "path/path_file.hpp"
#include "time/time_point.hpp"

using namespace curvetrack;
namespace msg = curvetrack_msgs::msg;

namespace {

const std::string kTrainingPath = std::string(CURVETRACK_SOURCE_DIR) + "/deploy/paths/training.yaml";

msg::Path path_message(std::uint32_t id = 1, InputBox box = {})
{
  const path::PathFile pf = path::load_path_file(kTrainingPath);
  msg::Path m;
  m.path_id(id);
  m.closed(pf.path.closed());
  m.v_d(pf.v_d);
  m.length(pf.path.length());
  m.box().v_min(box.v_min);
  m.box().v_max(box.v_max);
  m.box().w_max(box.w_max);
  for (const auto& c : pf.path.control_points()) {
    msg::Point2 p;
    p.x(c.x());
    p.y(c.y());
    m.control_points().push_back(p);
  }
  return m;
}

path::Path training_path() { return path::load_path_file(kTrainingPath).path; }

std::int64_t ns(double seconds) { return time::seconds_to_nanoseconds(seconds); }

estimation::VehicleEstimate state(double t, double x, double y, double psi)
{
  estimation::VehicleEstimate s;
  s.stamp_ns = ns(t);
  s.pose = PlanarPose{x, y, psi};
  s.course = psi;
  s.v = 19.0;
  s.status = estimation::EstimateStatus::kOk;
  return s;
}

msg::Policy policy_message(std::uint32_t version, const Eigen::VectorXd& W, const std::string& basis = "trig9",
                           std::vector<double> params = {50.0})
{
  msg::Policy p;
  p.version(version);
  p.basis(basis);
  p.basis_params(params);
  p.weights(std::vector<double>(W.data(), W.data() + W.size()));
  std::array<double, 9> q{1, 0, 0, 0, 1, 0, 0, 0, 1};
  p.q(q);
  p.r(std::array<double, 4>{1, 0, 0, 1});
  return p;
}

controller::ControllerParams params(const std::string& kind = "irl")
{
  controller::ControllerParams p;
  p.kind = control::parse_controller_kind(kind);
  return p;
}

msg::EpisodeStart episode(std::uint32_t id, double t, double s0, std::uint32_t path_id = 1)
{
  msg::EpisodeStart e;
  time::to_idl(ns(t), e.header().stamp());
  e.vehicle("/uav1");
  e.episode(id);
  e.kind(msg::EpisodeStart_Constants::KIND_RESET_FRENET);
  e.path_id(path_id);
  e.s0(s0);
  return e;
}

// Flies the kinematic model in closed loop with the controller for `duration` from error e0 at s0.
struct FlightResult {
  double final_abs_y_e = 0.0;
  int outside_box = 0;
  int commands = 0;
  int samples = 0;
};

FlightResult fly(controller::OnboardController& c, const Eigen::Vector3d& e0, double s0, double duration, double dt = 0.02)
{
  const path::Path p = training_path();
  c.on_episode(episode(1, 0.0, s0));
  const PlanarPose start = control::pose_from_error(e0, p.at(s0));
  model::KinematicModel m;
  PlanarPose pose{start.x, start.y, start.psi};
  FlightResult r;
  const InputBox box;
  for (int k = 0; k * dt < duration; ++k) {
    auto out = c.on_state(state(k * dt, pose.x, pose.y, pose.psi));
    if (!out) continue;
    ++r.commands;
    if (!box.contains(out->command.u_v(), out->command.u_w())) ++r.outside_box;
    if (out->sample) ++r.samples;
    r.final_abs_y_e = std::abs(out->tracking.y_e());
    pose = m.step(pose, out->command.u_v(), out->command.u_w(), dt);
  }
  return r;
}

}  // namespace

TEST(OnboardController, NoPathNoCommand)
{
  controller::OnboardController c(params());
  EXPECT_FALSE(c.on_state(state(0.0, 0, 0, 0)).has_value());
  EXPECT_EQ(c.counters().states_without_path, 1);
  EXPECT_FALSE(c.safe_command(ns(10.0)).has_value());
}

TEST(OnboardController, TheStateBeforeThePathIsAnsweredOnceThePathArrives)
{
  controller::OnboardController c(params());
  const path::PathPoint p0 = training_path().at(0.0);
  EXPECT_FALSE(c.answer_unanswered(ns(0.0)).has_value());  // nothing seen, no path
  EXPECT_FALSE(c.on_state(state(0.0, p0.x, p0.y, p0.psi)).has_value());
  EXPECT_FALSE(c.on_state(state(0.02, p0.x, p0.y, p0.psi)).has_value());
  EXPECT_FALSE(c.answer_unanswered(ns(0.02)).has_value());  // still no path
  ASSERT_EQ(c.set_path(path_message()), "");
  auto out = c.answer_unanswered(ns(0.02));
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(time::from_idl(out->command.state_stamp()), ns(0.02));  // the newest one
  EXPECT_FALSE(c.answer_unanswered(ns(0.02)).has_value());         // once
  EXPECT_FALSE(c.on_state(state(0.02, p0.x, p0.y, p0.psi)).has_value());  // and not again as a new state
}

TEST(OnboardController, ANonFiniteStateIsRefusedNamingTheFieldAndTheNextGoodOneIsFlown)
{
  // (A state message with an invalid stamp never becomes an estimate: dds/sample_rules.hpp drops
  // it at the subscription, and estimation::from_msg refuses it: tests/common/estimation.)
  controller::OnboardController c(params());
  const path::PathPoint p0 = training_path().at(0.0);
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_TRUE(c.on_state(state(0.02, p0.x, p0.y, p0.psi)).has_value());
  estimation::VehicleEstimate nan = state(0.04, std::nan(""), p0.y, p0.psi);
  EXPECT_FALSE(c.on_state(nan).has_value());
  EXPECT_EQ(c.counters().rejected_states, 1);
  EXPECT_EQ(c.last_rejection().field, "x, y or psi");
  EXPECT_TRUE(c.on_state(state(0.06, p0.x, p0.y, p0.psi)).has_value());
}

TEST(OnboardController, AnEpisodeStartWithAnInvalidStampIsRefused)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  msg::EpisodeStart e = episode(3, 1.0, 0.0);
  e.header().stamp().nanosec(1'000'000'000u);
  EXPECT_FALSE(c.on_episode(e));
  EXPECT_EQ(c.counters().rejected_episodes, 1);
  EXPECT_EQ(c.counters().episodes, 0);
  EXPECT_EQ(c.episode(), 0u);
  EXPECT_EQ(c.last_rejection().field, "header.stamp");
}

TEST(OnboardController, AStaleUnansweredStateIsDropped)
{
  controller::OnboardController c(params());
  const path::PathPoint p0 = training_path().at(0.0);
  EXPECT_FALSE(c.on_state(state(0.0, p0.x, p0.y, p0.psi)).has_value());
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_FALSE(c.answer_unanswered(ns(c.params().state_timeout + 0.1)).has_value());
  // Without a clock (sim time before the first /clock) it is answered.
  controller::OnboardController d(params());
  EXPECT_FALSE(d.on_state(state(0.0, p0.x, p0.y, p0.psi)).has_value());
  ASSERT_EQ(d.set_path(path_message()), "");
  EXPECT_TRUE(d.answer_unanswered(std::nullopt).has_value());
}

TEST(OnboardController, CommandOnThePathIsTheFeedForwardInsideTheBox)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  const path::PathPoint p0 = training_path().at(0.0);
  auto out = c.on_state(state(0.0, p0.x, p0.y, p0.psi));
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR(out->tracking.y_e(), 0.0, 1e-6);
  EXPECT_NEAR(out->tracking.x_e(), 0.0, 1e-6);
  EXPECT_TRUE(InputBox{}.contains(out->command.u_v(), out->command.u_w()));
  EXPECT_EQ(out->command.controller(), "irl");
  EXPECT_EQ(out->command.policy_version(), 0u);
  EXPECT_EQ(time::from_idl(out->command.state_stamp()), 0);
  EXPECT_FALSE(out->command.safe_mode());
  // A state that is not newer gives no second command.
  EXPECT_FALSE(c.on_state(state(0.0, p0.x, p0.y, p0.psi)).has_value());
  EXPECT_EQ(c.counters().old_states, 1);
}

TEST(OnboardController, InitializingStatesGetTheSafeCommandAndDoNotAnchorTheVtp)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  // The estimator's first states, before a GNSS fix: zeros, status INITIALIZING.
  estimation::VehicleEstimate init = state(0.0, 0.0, 0.0, 0.0);
  init.status = estimation::EstimateStatus::kInitializing;
  auto out = c.on_state(init);
  ASSERT_TRUE(out.has_value());
  EXPECT_TRUE(out->command.safe_mode());
  EXPECT_EQ(out->command.controller(), "initializing");
  EXPECT_FALSE(out->has_tracking);
  EXPECT_EQ(time::from_idl(out->command.state_stamp()), 0);  // answers that step (lockstep)
  EXPECT_EQ(c.counters().unusable_states, 1);
  // The first usable state anchors the VTP at its own nearest point, far along the path.
  const path::PathPoint p = training_path().at(1500.0);
  out = c.on_state(state(0.02, p.x, p.y, p.psi));
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->command.safe_mode());
  EXPECT_TRUE(out->has_tracking);
  EXPECT_NEAR(out->tracking.s(), 1500.0, 1.0);
  EXPECT_NEAR(out->tracking.y_e(), 0.0, 1e-3);
}

TEST(OnboardController, RefusesABadPathAndKeepsTheOld)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message(1)), "");
  msg::Path bad = path_message(2);
  bad.control_points().resize(2);
  EXPECT_NE(c.set_path(bad), "");
  EXPECT_EQ(c.path_id(), 1u);
  EXPECT_EQ(c.counters().rejected_paths, 1);
  msg::Path infeasible = path_message(3);
  infeasible.v_d(30.0);
  EXPECT_NE(c.set_path(infeasible), "");
  EXPECT_EQ(c.path_id(), 1u);
}

TEST(OnboardController, PolicyUpdatesAreChecked)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  const Eigen::VectorXd W = c.policy()->weights;
  using controller::PolicyDecision;
  EXPECT_EQ(c.offer_policy(policy_message(2, W * 1.1)), PolicyDecision::kApplied);
  EXPECT_EQ(c.policy_version(), 2u);
  EXPECT_EQ(c.offer_policy(policy_message(2, W * 1.1)), PolicyDecision::kDuplicate);
  EXPECT_EQ(c.offer_policy(policy_message(1, W)), PolicyDecision::kOlder);
  Eigen::VectorXd nan = W;
  nan[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.offer_policy(policy_message(3, nan)), PolicyDecision::kNonFinite);
  EXPECT_EQ(c.offer_policy(policy_message(3, W.head(5))), PolicyDecision::kWrongSize);
  EXPECT_EQ(c.offer_policy(policy_message(3, W, "no_such_basis", {})), PolicyDecision::kUnknownBasis);
  EXPECT_EQ(c.policy_version(), 2u);
  EXPECT_EQ(c.counters().rejected_policies, 4);
  EXPECT_EQ(c.counters().policies_applied, 1);
  EXPECT_EQ(c.counters().duplicate_policies, 1);
  // The applied weights are the ones flown.
  EXPECT_TRUE(c.policy()->weights.isApprox(W * 1.1));
  const path::PathPoint p0 = training_path().at(100.0);
  c.on_episode(episode(1, 0.0, 100.0));
  auto out = c.on_state(state(0.0, p0.x + 5, p0.y + 20, p0.psi));
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->command.policy_version(), 2u);
}

TEST(OnboardController, BaselinesRefusePolicies)
{
  controller::OnboardController c(params("bs"));
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_EQ(c.offer_policy(policy_message(5, Eigen::VectorXd::Ones(9))), controller::PolicyDecision::kNotIrl);
}

TEST(OnboardController, SafeCommandWhenTheStateIsStale)
{
  controller::ControllerParams p = params();
  p.state_timeout = 0.5;
  controller::OnboardController c(p);
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_FALSE(c.safe_command(ns(5.0)).has_value());  // no state yet: nothing to be stale
  const path::PathPoint p0 = training_path().at(0.0);
  ASSERT_TRUE(c.on_state(state(1.0, p0.x, p0.y, p0.psi)).has_value());
  EXPECT_FALSE(c.safe_command(ns(1.4)).has_value());
  auto safe = c.safe_command(ns(1.6));
  ASSERT_TRUE(safe.has_value());
  EXPECT_TRUE(safe->safe_mode());
  EXPECT_EQ(safe->controller(), "safe");
  EXPECT_DOUBLE_EQ(safe->u_v(), 19.0);  // v_d, inside the box
  EXPECT_DOUBLE_EQ(safe->u_w(), 0.0);
  EXPECT_EQ(time::from_idl(safe->state_stamp()), ns(1.6));  // the clock time: lockstep keeps stepping
  EXPECT_TRUE(c.in_safe_mode());
  EXPECT_EQ(c.counters().stale_state, 1);
  // A fresh state ends the safe mode.
  ASSERT_TRUE(c.on_state(state(1.62, p0.x, p0.y, p0.psi)).has_value());
  EXPECT_FALSE(c.in_safe_mode());
}

TEST(OnboardController, SafeSpeedIsClampedIntoTheBox)
{
  controller::OnboardController c(params("bs"));
  msg::Path m = path_message(1, InputBox{10.0, 18.0, 0.6});
  m.v_d(15.0);
  ASSERT_EQ(c.set_path(m), "");
  const path::PathPoint p0 = training_path().at(0.0);
  ASSERT_TRUE(c.on_state(state(0.0, p0.x, p0.y, p0.psi)).has_value());
  auto safe = c.safe_command(ns(2.0));
  ASSERT_TRUE(safe.has_value());
  EXPECT_DOUBLE_EQ(safe->u_v(), 15.0);
  EXPECT_TRUE((InputBox{10.0, 18.0, 0.6}.contains(safe->u_v(), safe->u_w())));
}

TEST(OnboardController, EpisodeRestartsTheVtpAndTagsCommands)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  const path::Path p = training_path();
  const path::PathPoint a = p.at(0.0);
  ASSERT_TRUE(c.on_state(state(1.0, a.x, a.y, a.psi)).has_value());
  // The state at t_r = 1.0 was already answered with episode 0: the restart asks for a recompute.
  EXPECT_TRUE(c.on_episode(episode(7, 1.0, 500.0)));
  auto again = c.recompute();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->command.episode(), 7u);
  EXPECT_NEAR(again->tracking.s(), 500.0, 1e-6);
  // The VTP then runs at v_d from s0.
  const path::PathPoint b = p.at(500.0 + 19.0 * 0.5);
  auto later = c.on_state(state(1.5, b.x, b.y, b.psi));
  ASSERT_TRUE(later.has_value());
  EXPECT_NEAR(later->tracking.s(), 509.5, 1e-6);
  EXPECT_NEAR(later->tracking.y_e(), 0.0, 1e-6);
  // States from before the episode start are ignored; a latched duplicate changes nothing.
  EXPECT_FALSE(c.on_episode(episode(7, 1.0, 500.0)));
  EXPECT_FALSE(c.on_episode(episode(8, 3.0, 100.0)));
  EXPECT_FALSE(c.on_state(state(2.0, b.x, b.y, b.psi)).has_value());
}

TEST(OnboardController, EpisodeBeforePathIsAppliedWithIt)
{
  controller::OnboardController c(params());
  EXPECT_FALSE(c.on_episode(episode(3, 0.0, 200.0)));
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_EQ(c.episode(), 3u);
  const path::PathPoint q = training_path().at(200.0);
  auto out = c.on_state(state(0.0, q.x, q.y, q.psi));
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR(out->tracking.s(), 200.0, 1e-6);
}

TEST(OnboardController, IrlSamplesIntegrateTheCostAtTheControlRate)
{
  controller::ControllerParams p = params();
  p.sample_interval = 0.1;
  controller::OnboardController c(p);
  ASSERT_EQ(c.set_path(path_message()), "");
  c.on_episode(episode(1, 0.0, 300.0));
  const path::Path path = training_path();
  const PlanarPose start = control::pose_from_error(Eigen::Vector3d(10.0, -20.0, 0.5), path.at(300.0));
  model::KinematicModel model;
  PlanarPose pose{start.x, start.y, start.psi};
  const double dt = 0.02;
  std::vector<msg::IrlSample> samples;
  std::vector<double> cost_rate, u_cost;
  double manual = 0.0;
  std::vector<double> rates;
  for (int k = 0; k <= 50; ++k) {
    auto out = c.on_state(state(k * dt, pose.x, pose.y, pose.psi));
    ASSERT_TRUE(out.has_value());
    rates.push_back(out->tracking.cost_rate());
    if (out->sample) samples.push_back(*out->sample);
    pose = model.step(pose, out->command.u_v(), out->command.u_w(), dt);
  }
  ASSERT_EQ(samples.size(), 10u);  // 1 s of flight, T = 0.1 s back to back
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_NEAR(samples[i].interval(), 0.1, 1e-9);
    EXPECT_EQ(samples[i].policy_version(), 0u);
    EXPECT_EQ(samples[i].episode(), 1u);
    EXPECT_EQ(samples[i].sequence_number(), i + 1);
    EXPECT_GT(samples[i].rho(), 0.0);
    if (i > 0) {
      for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(samples[i].e_start()[j], samples[i - 1].e_end()[j]);  // back to back
    }
  }
  // rho is bounded by the rates' extremes over the interval times T.
  const double max_rate = *std::max_element(rates.begin(), rates.begin() + 6);
  const double min_rate = *std::min_element(rates.begin(), rates.begin() + 6);
  EXPECT_LE(samples[0].rho(), max_rate * 0.1 + 1e-9);
  EXPECT_GE(samples[0].rho(), min_rate * 0.1 - 1e-9);
  (void)manual;
}

// The controller (DDS samples) and the offline trainer (learning/closed_loop.cpp) integrate rho with
// the same class; flown on the same kinematic episode, they must give the same samples. The state
// carries the heading rate the kinematic vehicle arrives with (the last command), which is what the
// trainer prices with heading_rate_cost. Returns the onboard samples.
std::vector<msg::IrlSample> expect_onboard_samples_are_the_trainers(double heading_rate_cost)
{
  controller::ControllerParams p = params();
  p.sample_interval = 0.1;
  p.heading_rate_cost = heading_rate_cost;
  controller::OnboardController c(p);
  EXPECT_EQ(c.set_path(path_message()), "");
  const double s0 = 300.0, dt = 0.02, duration = 4.0;
  const Eigen::Vector3d e0(10.0, -20.0, 0.5);
  c.on_episode(episode(1, 0.0, s0));
  const path::Path path = training_path();
  const PlanarPose start = control::pose_from_error(e0, path.at(s0));
  model::KinematicModel model;
  PlanarPose pose{start.x, start.y, start.psi};
  std::vector<msg::IrlSample> onboard;
  double heading_rate = 0.0;
  for (int k = 0; k * dt <= duration + 1e-9; ++k) {
    estimation::VehicleEstimate m = state(k * dt, pose.x, pose.y, pose.psi);
    m.psi_rate = heading_rate;
    auto out = c.on_state(m);
    EXPECT_TRUE(out.has_value());
    if (!out) return onboard;
    if (out->sample) onboard.push_back(*out->sample);
    pose = model.step(pose, out->command.u_v(), out->command.u_w(), dt);
    heading_rate = out->command.u_w();
  }

  control::CriticPolicy cp;
  cp.basis = c.policy()->basis;
  cp.weights = c.policy()->weights;
  cp.cost = c.policy()->cost;
  cp.box = InputBox{};
  control::IrlController law(cp);
  learning::EpisodeSettings st;
  st.dt = dt;
  st.duration = duration;
  st.v_d = path::load_path_file(kTrainingPath).v_d;
  st.s0 = s0;
  st.e0 = e0;
  st.cost = cp.cost;
  st.heading_rate_cost = heading_rate_cost;
  st.sample_interval = 0.1;
  const learning::EpisodeResult offline = learning::EpisodeRunner(path).run(law, st);

  EXPECT_EQ(onboard.size(), 40u);  // 4 s, T = 0.1 s back to back
  EXPECT_EQ(offline.samples.size(), onboard.size());
  if (offline.samples.size() != onboard.size()) return onboard;
  for (std::size_t i = 0; i < onboard.size(); ++i) {
    const learning::IrlSample& o = offline.samples[i];
    EXPECT_NEAR(onboard[i].rho(), o.rho, 1e-9 * (1.0 + std::abs(o.rho))) << i;
    EXPECT_NEAR(onboard[i].interval(), o.interval, 1e-12) << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(onboard[i].e_start()[j], o.e_start[j], 1e-9) << i << " " << j;
      EXPECT_NEAR(onboard[i].e_end()[j], o.e_end[j], 1e-9) << i << " " << j;
    }
  }
  return onboard;
}

TEST(OnboardController, IrlSamplesAreTheOfflineTrainersOnTheSameFlight)
{
  expect_onboard_samples_are_the_trainers(0.0);
}

TEST(OnboardController, AHeadingRateCostAddsToRhoAsTheOfflineTrainersDoes)
{
  const std::vector<msg::IrlSample> paper = expect_onboard_samples_are_the_trainers(0.0);
  const std::vector<msg::IrlSample> priced = expect_onboard_samples_are_the_trainers(5.0);
  ASSERT_EQ(priced.size(), paper.size());
  // The same flight (the term is in rho only, not in the law), so the same errors; rho grows by the
  // priced deviation of the rate from the feed-forward while the vehicle turns onto the path.
  int grown = 0;
  for (std::size_t i = 0; i < paper.size(); ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(priced[i].e_end()[j], paper[i].e_end()[j]) << i;
    EXPECT_GE(priced[i].rho(), paper[i].rho() - 1e-12) << i;
    if (priced[i].rho() > paper[i].rho() * 1.01) ++grown;
  }
  EXPECT_GE(grown, 5);
}

TEST(OnboardController, PolicySwitchDropsTheOpenInterval)
{
  controller::OnboardController c(params());
  ASSERT_EQ(c.set_path(path_message()), "");
  const path::Path path = training_path();
  const path::PathPoint q = path.at(0.0);
  int samples_v0 = 0, samples_v5 = 0;
  for (int k = 0; k < 30; ++k) {
    if (k == 7) {
      ASSERT_EQ(c.offer_policy(policy_message(5, c.policy()->weights * 0.9)), controller::PolicyDecision::kApplied);
    }
    const path::PathPoint r = path.at(19.0 * 0.02 * k);
    auto out = c.on_state(state(0.02 * k, r.x, r.y + 1.0, r.psi));
    ASSERT_TRUE(out.has_value());
    if (out->sample) (out->sample->policy_version() == 0 ? samples_v0 : samples_v5)++;
  }
  (void)q;
  EXPECT_EQ(samples_v0, 1);  // [0, 0.1]; the interval open at the switch is dropped
  EXPECT_EQ(c.counters().dropped_intervals, 1);
  EXPECT_GE(samples_v5, 3);
}

TEST(OnboardController, EveryKindConvergesOnTheKinematicModelWithinTheBox)
{
  for (const std::string& kind : control::controller_kinds()) {
    controller::OnboardController c(params(kind));
    ASSERT_EQ(c.set_path(path_message()), "") << kind;
    const FlightResult r = fly(c, Eigen::Vector3d(0.0, 30.0, 0.3), 200.0, 60.0);
    EXPECT_EQ(r.outside_box, 0) << kind;
    EXPECT_EQ(c.counters().clipped_commands, 0) << kind;
    EXPECT_EQ(r.commands, 3000) << kind;
    EXPECT_LT(r.final_abs_y_e, 5.0) << kind;
    if (kind == "irl") EXPECT_EQ(r.samples, 599) << kind;  // 60 s / 0.1 s, the last interval still open
    else EXPECT_EQ(r.samples, 0) << kind;
  }
}

TEST(OnboardController, WindAwareFeedForwardHoldsTheGroundTrackInTheEstimatedWind)
{
  const path::PathPoint p0 = training_path().at(0.0);
  const Eigen::Vector2d tangent(std::cos(p0.psi), std::sin(p0.psi));
  estimation::VehicleEstimate s = state(0.0, p0.x, p0.y, p0.psi);
  s.wind = 3.0 * tangent;  // a 3 m/s tail wind
  controller::ControllerParams wind_aware = params("plos");
  wind_aware.feedforward.mode = control::FeedforwardMode::kWindAware;
  for (const bool aware : {false, true}) {
    controller::OnboardController c(aware ? wind_aware : params("plos"));
    ASSERT_EQ(c.set_path(path_message()), "");
    const auto out = c.on_state(s);
    ASSERT_TRUE(out.has_value());
    const double v_d = path_message().v_d();
    EXPECT_NEAR(out->tracking.u_bar_v(), aware ? v_d - 3.0 : v_d, 1e-9) << aware;
    EXPECT_NEAR(out->tracking.u_bar_w(), aware ? p0.kappa * v_d * v_d / (v_d - 3.0) : p0.kappa * v_d, 1e-9) << aware;
  }
  // An unknown (non-finite) wind counts as still air.
  s.wind = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  controller::OnboardController c(wind_aware);
  ASSERT_EQ(c.set_path(path_message()), "");
  const auto out = c.on_state(s);
  ASSERT_TRUE(out.has_value());
  EXPECT_NEAR(out->tracking.u_bar_v(), path_message().v_d(), 1e-9);
}

TEST(OnboardController, EveryKindReportsTheTrackingCostYardstick)
{
  // 10 m off the path: cost_rate = q_y y_e^2 (+ the input term) with tracking_cost's Q for every kind.
  const path::PathPoint p0 = training_path().at(0.0);
  const double nx = -std::sin(p0.psi), ny = std::cos(p0.psi);
  for (const std::string& kind : control::controller_kinds()) {
    controller::ControllerParams a = params(kind), b = params(kind);
    b.tracking_q_diag = {1.0, 4.0, 1.0};
    controller::OnboardController ca(a), cb(b);
    ASSERT_EQ(ca.set_path(path_message()), "");
    ASSERT_EQ(cb.set_path(path_message()), "");
    const auto oa = ca.on_state(state(0.0, p0.x + 10 * nx, p0.y + 10 * ny, p0.psi));
    const auto ob = cb.on_state(state(0.0, p0.x + 10 * nx, p0.y + 10 * ny, p0.psi));
    ASSERT_TRUE(oa && ob) << kind;
    const double y2 = oa->tracking.y_e() * oa->tracking.y_e();
    EXPECT_NEAR(ob->tracking.cost_rate() - oa->tracking.cost_rate(), 3.0 * y2, 1e-6 * y2) << kind;
  }
}

TEST(OnboardController, PolicyFileIsFlownAsVersionZero)
{
  const learning::PolicyFile pf = learning::load_policy_file(std::string(CURVETRACK_SOURCE_DIR) + "/deploy/policies/default.yaml");
  controller::OnboardController c(params(), pf);
  ASSERT_EQ(c.set_path(path_message()), "");
  EXPECT_TRUE(c.policy()->weights.isApprox(pf.policy.weights));
  EXPECT_EQ(c.policy_version(), 0u);
  // A learner's first version replaces it.
  EXPECT_EQ(c.offer_policy(policy_message(1, pf.policy.weights * 0.5)), controller::PolicyDecision::kApplied);
}

// vtp: progress (beyond the paper): the target keeps to the vehicle. A vehicle that stands still on
// the path keeps its target where it is (the paper's VTP runs away at v_d), and one that flies 12 m/s
// along the path moves it at 12 m/s: the tracking error stays the cross-track and heading error.
TEST(OnboardController, ProgressTargetKeepsToTheVehicleWhereThePapersVtpRunsAway)
{
  const path::Path p = training_path();
  auto run = [&](controller::TargetMode mode, double ground_speed) {
    controller::ControllerParams cp = params("plos");
    cp.vtp = mode;
    controller::OnboardController c(cp);
    EXPECT_EQ(c.set_path(path_message()), "");
    c.on_episode(episode(1, 0.0, 100.0));
    double x_e = 0.0, s = 0.0;
    for (int k = 0; k <= 100; ++k) {  // 2 s
      const path::PathPoint at = p.at(100.0 + ground_speed * 0.02 * k);
      estimation::VehicleEstimate m = state(0.02 * k, at.x, at.y, at.psi);
      m.ground_speed = ground_speed;
      auto out = c.on_state(m);
      EXPECT_TRUE(out.has_value());
      if (!out) break;
      x_e = out->tracking.x_e();
      s = out->tracking.s();
    }
    return std::make_pair(x_e, s);
  };
  const auto [still_x_e, still_s] = run(controller::TargetMode::kProgress, 0.0);
  EXPECT_NEAR(still_s, 100.0, 1e-9);
  EXPECT_NEAR(still_x_e, 0.0, 1e-9);
  const auto [moving_x_e, moving_s] = run(controller::TargetMode::kProgress, 12.0);
  EXPECT_NEAR(moving_s, 100.0 + 12.0 * 2.0, 0.05);
  EXPECT_NEAR(moving_x_e, 0.0, 0.05);
  const auto [time_x_e, time_s] = run(controller::TargetMode::kTime, 12.0);
  EXPECT_NEAR(time_s, 100.0 + 19.0 * 2.0, 1e-6);  // v_d 19 m/s, whatever the vehicle does
  EXPECT_LT(time_x_e, -13.0);                     // 14 m behind it
}

TEST(OnboardController, WithALagLeadTheLawFliesTheLedErrorAndTrackingReportsTheErrorAsItIs)
{
  const path::Path p = training_path();
  const double v_d = path::load_path_file(kTrainingPath).v_d, lead = 0.4, rate = 0.05;
  controller::ControllerParams cp = params();
  cp.sample_interval = 0.1;
  cp.lag_lead = lead;
  controller::OnboardController c(cp);
  controller::OnboardController plain(params());
  for (auto* each : {&c, &plain}) {
    ASSERT_EQ(each->set_path(path_message()), "");
    each->on_episode(episode(1, 0.0, 300.0));
  }
  const PlanarPose start = control::pose_from_error(Eigen::Vector3d(0.2, 0.5, 0.02), p.at(300.0));
  estimation::VehicleEstimate m = state(0.0, start.x, start.y, start.psi);
  m.psi_rate = rate;
  m.ground_speed = 19.0;
  const auto out = c.on_state(m);
  const auto out_plain = plain.on_state(m);
  ASSERT_TRUE(out && out_plain);
  // Tracking: the error as it is, the same with or without the lead.
  EXPECT_NEAR(out->tracking.x_e(), 0.2, 1e-9);
  EXPECT_NEAR(out->tracking.y_e(), 0.5, 1e-9);
  EXPECT_NEAR(out->tracking.psi_e(), 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(out->tracking.y_e(), out_plain->tracking.y_e());
  // The law: a different command, for the error led by 0.4 s (both inside the box's rate limit).
  EXPECT_LT(std::abs(out->command.u_w()), InputBox{}.w_max);
  EXPECT_GT(std::abs(out->command.u_w() - out_plain->command.u_w()), 1e-3)
      << out->command.u_w() << " " << out_plain->command.u_w();
  // The IRL sample starts at the led error: the led pose against the VTP 0.4 s on.
  std::optional<msg::IrlSample> sample;
  for (int k = 1; k <= 5 && !sample; ++k) {
    estimation::VehicleEstimate next = m;
    next.stamp_ns = ns(0.02 * k);
    if (auto o = c.on_state(next); o && o->sample) sample = o->sample;
  }
  ASSERT_TRUE(sample.has_value());
  const control::LedMotion led =
      control::lead_motion(start, 19.0 * Eigen::Vector2d(std::cos(start.psi), std::sin(start.psi)), rate, lead);
  const Eigen::Vector3d led_error = control::frenet_error(led.pose, p.at(300.0 + v_d * lead));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sample->e_start()[i], led_error[i], 1e-9) << i;
  EXPECT_GT(std::abs(sample->e_start()[1] - 0.5), 0.1);  // not the error as it is
}

namespace {

// The kinematic model with the heading rate lagging the command, r' = (u_w - r) / tau (an autopilot's
// roll loop, closed): RMS cross-track error over the last half of the flight, and how often u_w sat
// on its limit there.
std::pair<double, double> fly_lagged(controller::OnboardController& c, double tau, double duration)
{
  const path::Path p = training_path();
  c.on_episode(episode(1, 0.0, 200.0));
  const PlanarPose start = control::pose_from_error(Eigen::Vector3d(0.0, 20.0, 0.3), p.at(200.0));
  double x = start.x, y = start.y, psi = start.psi, r = 0.0, v = 19.0;
  const double dt = 0.02;
  double sum = 0.0;
  int n = 0, saturated = 0;
  const InputBox box;
  for (int k = 0; k * dt < duration; ++k) {
    estimation::VehicleEstimate m = state(k * dt, x, y, psi);
    m.psi_rate = r;
    m.ground_speed = v;
    m.v = v;
    const auto out = c.on_state(m);
    if (!out) return {std::numeric_limits<double>::infinity(), 1.0};
    const double u_w = out->command.u_w();
    if (k * dt >= duration / 2) {
      sum += out->tracking.y_e() * out->tracking.y_e();
      ++n;
      if (std::abs(u_w) >= 0.98 * box.w_max) ++saturated;
    }
    v = out->command.u_v();
    x += dt * v * std::cos(psi);
    y += dt * v * std::sin(psi);
    psi += dt * r;
    r += dt * (u_w - r) / tau;
  }
  return {std::sqrt(sum / n), static_cast<double>(saturated) / n};
}

}  // namespace

TEST(OnboardController, ALagLeadLetsTheLqrPolicyFlyALaggedHeadingRate)
{
  for (const double tau : {0.3, 0.5}) {
    controller::OnboardController plain(params());
    controller::ControllerParams cp = params();
    cp.lag_lead = tau;
    controller::OnboardController led(cp);
    for (auto* each : {&plain, &led}) ASSERT_EQ(each->set_path(path_message()), "");
    const auto [plain_rms, plain_sat] = fly_lagged(plain, tau, 60.0);
    const auto [led_rms, led_sat] = fly_lagged(led, tau, 60.0);
    std::cout << "[ figures ] tau " << tau << " s: y_e RMS over 30-60 s " << plain_rms << " m (saturated " << plain_sat
              << ") without the lead, " << led_rms << " m (" << led_sat << ") with it\n";
    // Without it the policy (designed for r = u_w) limit-cycles on its rate limit; with it, it tracks.
    EXPECT_GT(plain_rms, 1.0) << tau;
    EXPECT_GT(plain_sat, 0.5) << tau;
    EXPECT_LT(led_rms, 0.1) << tau;
    EXPECT_EQ(led_sat, 0.0) << tau;
  }
}
