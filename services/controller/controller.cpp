#include "controller/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/controller_factory.hpp"
#include "control/feedforward.hpp"
#include "control/irl_controller.hpp"
#include "control/lag_lead.hpp"
#include "learning/policy_iteration.hpp"
#include "path/path_message.hpp"
#include "time/time_point.hpp"

namespace curvetrack::controller {

namespace msg = curvetrack_msgs::msg;

const char* to_string(PolicyDecision d)
{
  switch (d) {
    case PolicyDecision::kApplied: return "applied";
    case PolicyDecision::kDuplicate: return "duplicate";
    case PolicyDecision::kOlder: return "not newer";
    case PolicyDecision::kUnknownBasis: return "unknown basis";
    case PolicyDecision::kWrongSize: return "wrong size";
    case PolicyDecision::kNonFinite: return "non-finite weight";
    case PolicyDecision::kInvalidCost: return "invalid cost";
    case PolicyDecision::kNotIrl: return "not an irl controller";
  }
  return "?";
}

namespace {

double seconds(std::int64_t ns) { return time::to_seconds(ns); }

bool finite(double v) { return std::isfinite(v); }

}  // namespace

OnboardController::OnboardController(ControllerParams params, std::optional<learning::PolicyFile> initial)
    : params_(std::move(params)),
      sampler_(learning::IrlSamplerParams{time::seconds_to_nanoseconds(params_.sample_interval),
                                          time::seconds_to_nanoseconds(params_.sample_spacing),
                                          time::seconds_to_nanoseconds(params_.max_step_gap)})
{
  cost_.Q = Eigen::Vector3d(params_.q_diag[0], params_.q_diag[1], params_.q_diag[2]).asDiagonal();
  cost_.r = Eigen::Vector2d(params_.r_diag[0], params_.r_diag[1]);
  tracking_cost_.Q =
      Eigen::Vector3d(params_.tracking_q_diag[0], params_.tracking_q_diag[1], params_.tracking_q_diag[2]).asDiagonal();
  tracking_cost_.r = Eigen::Vector2d(params_.tracking_r_diag[0], params_.tracking_r_diag[1]);
  params_.feedforward.validate();
  if (initial) {
    if (params_.kind != control::ControllerKind::kIrl)
      throw std::invalid_argument("controller: a policy file needs kind irl");
    initial->policy.validate();
    PolicyDefinition def;
    def.version = 0;
    def.basis = initial->policy.basis;
    def.weights = initial->policy.weights;
    def.cost = initial->policy.cost;
    policy_ = def;
    initial_from_file_ = true;
  }
}

std::string OnboardController::set_path(const msg::Path& m)
{
  if (m.path_id() != 0 && m.path_id() == path_id_) return "";
  auto refuse = [this](const std::string& why) {
    ++counters_.rejected_paths;
    return "mission/path refused: " + why;
  };
  if (m.path_id() == 0) return refuse("path_id 0");
  const InputBox box{m.box().v_min(), m.box().v_max(), m.box().w_max()};
  if (const std::string why = box.validation_error(); !why.empty()) return refuse("box: " + why);
  if (!(m.v_d() > box.v_min && m.v_d() < box.v_max)) return refuse("v_d outside the speed box (Assumption 1)");
  std::optional<path::Path> p;
  try {
    p.emplace(path::path_from_msg(m));
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  path_ = std::move(p);
  path_id_ = m.path_id();
  v_d_ = m.v_d();
  box_ = box;
  vtp_.reset();
  progress_.reset();
  close_interval(false);
  ++counters_.paths_applied;
  if (params_.kind == control::ControllerKind::kIrl && !policy_) {
    // The LQR initial policy (docs/algorithm.md section 7) needs v_d: it is built with the first path.
    auto basis = std::shared_ptr<const control::CriticBasis>(control::make_basis(params_.basis, params_.basis_params));
    PolicyDefinition def;
    def.version = 0;
    def.basis = basis;
    def.weights = learning::lqr_initial_weights(*basis, v_d_, cost_);
    def.cost = cost_;
    policy_ = def;
  }
  rebuild_controller();
  if (pending_episode_ && (pending_episode_->path_id() == path_id_ ||
                           pending_episode_->kind() == msg::EpisodeStart_Constants::KIND_RESET_POSE)) {
    msg::EpisodeStart ep = *pending_episode_;
    pending_episode_.reset();
    have_episode_ = false;
    on_episode(ep);
  }
  return "";
}

void OnboardController::rebuild_controller()
{
  if (!path_) return;
  if (params_.kind == control::ControllerKind::kIrl) {
    control::CriticPolicy cp;
    cp.basis = policy_->basis;
    cp.weights = policy_->weights;
    cp.cost = policy_->cost;
    cp.box = box_;
    law_ = std::make_unique<control::IrlController>(cp);
  } else {
    law_ = control::make_baseline(params_.kind, box_);
  }
}

PolicyDecision OnboardController::offer_policy(const msg::Policy& m, std::string* why)
{
  auto decide = [&](PolicyDecision d, const std::string& text) {
    if (why) *why = text;
    if (d == PolicyDecision::kApplied) ++counters_.policies_applied;
    else if (d == PolicyDecision::kDuplicate) ++counters_.duplicate_policies;
    else ++counters_.rejected_policies;
    return d;
  };
  if (params_.kind != control::ControllerKind::kIrl)
    return decide(PolicyDecision::kNotIrl, std::string("controller kind is ") + control::to_string(params_.kind));
  const std::uint32_t current = policy_ ? policy_->version : 0;
  const bool have_any = policy_.has_value();
  if (have_any && m.version() <= current) {
    if (m.version() == current && policy_->basis && policy_->basis->name() == m.basis() &&
        static_cast<int>(m.weights().size()) == policy_->weights.size()) {
      bool same = true;
      for (int i = 0; i < policy_->weights.size(); ++i) same = same && policy_->weights[i] == m.weights()[i];
      if (same) return decide(PolicyDecision::kDuplicate, "version " + std::to_string(m.version()) + " already flown");
    }
    // Version 0 is the controller's own initial policy: any learner version >= 1 replaces it.
    if (!(current == 0 && m.version() > 0))
      return decide(PolicyDecision::kOlder, "version " + std::to_string(m.version()) + " is not newer than " + std::to_string(current));
  }
  std::shared_ptr<const control::CriticBasis> basis;
  try {
    basis = control::make_basis(m.basis(), m.basis_params());
  } catch (const std::exception& e) {
    return decide(PolicyDecision::kUnknownBasis, e.what());
  }
  if (static_cast<int>(m.weights().size()) != basis->size())
    return decide(PolicyDecision::kWrongSize, "basis " + m.basis() + " has " + std::to_string(basis->size()) + " weights, got " +
                                                  std::to_string(m.weights().size()));
  Eigen::VectorXd W(basis->size());
  for (int i = 0; i < basis->size(); ++i) {
    if (!finite(m.weights()[i])) return decide(PolicyDecision::kNonFinite, "weight " + std::to_string(i) + " is not finite");
    W[i] = m.weights()[i];
  }
  control::CostWeights cost;
  for (int i = 0; i < 9; ++i) cost.Q(i / 3, i % 3) = m.q()[i];
  cost.r = Eigen::Vector2d(m.r()[0], m.r()[3]);
  if (const std::string bad = cost.validation_error(); !bad.empty()) return decide(PolicyDecision::kInvalidCost, bad);
  PolicyDefinition def{m.version(), basis, W, cost};
  policy_ = def;
  rebuild_controller();  // between two steps: the node serialises this with on_state
  return decide(PolicyDecision::kApplied, "version " + std::to_string(m.version()));
}

void OnboardController::restart_vtp(double s0, std::int64_t t0_ns)
{
  if (!path_) return;
  const double s = path_->closed() ? s0 : std::clamp(s0, 0.0, path_->length());
  // The VTP runs on the time since its start, taken in integer nanoseconds: the same flight from
  // another start time gives the same doubles (reproducible lockstep episodes).
  vtp_.emplace(*path_, v_d_, s, 0.0);
  vtp_t0_ns_ = t0_ns;
  if (params_.vtp == TargetMode::kProgress) {
    progress_.emplace(*path_, params_.progress_target, s);
    progress_stamp_ns_ = t0_ns;
  }
  if (law_) law_->reset();
}

bool OnboardController::reject(std::int64_t& counter, std::string field, std::string why)
{
  ++counter;
  last_rejection_ = SampleRejection{std::move(field), std::move(why)};
  return false;
}

bool OnboardController::on_episode(const msg::EpisodeStart& m)
{
  if (const std::string why = time::idl_stamp_problem(m.header().stamp()); !why.empty())
    return reject(counters_.rejected_episodes, "header.stamp", why);
  const std::int64_t t_r = time::from_idl(m.header().stamp());
  if (have_episode_ && m.episode() == episode_ && t_r == episode_stamp_ns_) return false;
  if (!path_ || (m.kind() == msg::EpisodeStart_Constants::KIND_RESET_FRENET && m.path_id() != path_id_)) {
    pending_episode_ = m;  // applied when its path arrives
    return false;
  }
  episode_ = m.episode();
  have_episode_ = true;
  episode_stamp_ns_ = t_r;
  ++counters_.episodes;
  double s0 = m.s0();
  // A pose reset: the VTP starts abeam the vehicle.
  if (m.kind() == msg::EpisodeStart_Constants::KIND_RESET_POSE) s0 = path_->nearest(m.x(), m.y());
  restart_vtp(s0, t_r);
  if (sampler_.abandon(true)) ++counters_.dropped_intervals;
  return have_state_ && last_stamp_ns_ >= t_r;
}

void OnboardController::close_interval(bool count_drop)
{
  if (sampler_.abandon(false) && count_drop) ++counters_.dropped_intervals;
}

std::optional<StepOutput> OnboardController::on_state(const estimation::VehicleEstimate& state)
{
  return step(state, false);
}

std::optional<StepOutput> OnboardController::recompute()
{
  if (!have_state_) return std::nullopt;
  return step(last_state_, true);
}

std::optional<StepOutput> OnboardController::answer_unanswered(std::optional<std::int64_t> now_ns)
{
  if (!path_ || !unanswered_) return std::nullopt;
  const estimation::VehicleEstimate m = *unanswered_;
  unanswered_.reset();
  if (now_ns && *now_ns - m.stamp_ns > time::seconds_to_nanoseconds(params_.state_timeout)) return std::nullopt;
  return step(m, false);
}

msg::ControlCommand OnboardController::make_safe(std::int64_t now_ns, const char* label)
{
  msg::ControlCommand c;
  time::to_idl(now_ns, c.header().stamp());
  time::to_idl(now_ns, c.state_stamp());
  c.u_v(std::clamp(v_d_, box_.v_min, box_.v_max));
  c.u_w(0.0);
  c.controller(label);
  c.policy_version(policy_version());
  c.episode(episode_);
  c.safe_mode(true);
  return c;
}

std::optional<msg::ControlCommand> OnboardController::safe_command(std::int64_t now_ns)
{
  if (!path_ || !have_state_) return std::nullopt;
  if (now_ns - last_stamp_ns_ <= time::seconds_to_nanoseconds(params_.state_timeout)) return std::nullopt;
  safe_mode_ = true;
  ++counters_.stale_state;
  close_interval(true);
  return make_safe(now_ns);
}

std::optional<StepOutput> OnboardController::step(const estimation::VehicleEstimate& m, bool recomputing)
{
  if (!path_) {
    ++counters_.states_without_path;
    if (!unanswered_ || m.stamp_ns > unanswered_->stamp_ns) unanswered_ = m;
    return std::nullopt;
  }
  const double heading = params_.heading_source == "course" ? m.course : m.pose.psi;
  if (!finite(m.pose.x) || !finite(m.pose.y) || !finite(heading)) {
    reject(counters_.rejected_states, params_.heading_source == "course" ? "x, y or course" : "x, y or psi",
           "not finite");
    return std::nullopt;
  }
  const std::int64_t t_ns = m.stamp_ns;
  if (!recomputing && have_state_ && t_ns <= last_stamp_ns_) {
    ++counters_.old_states;
    return std::nullopt;
  }
  if (have_episode_ && t_ns < episode_stamp_ns_) {
    ++counters_.old_states;
    return std::nullopt;
  }
  // Status initializing (no fix yet: zeros) or failed. Such a state must not anchor the VTP or
  // enter an IRL sample; it is answered with the safe command, stamped for it, so a lockstep sim
  // keeps stepping while the estimator starts.
  using estimation::EstimateStatus;
  if (m.status == EstimateStatus::kInitializing || m.status == EstimateStatus::kFailed) {
    ++counters_.unusable_states;
    last_stamp_ns_ = t_ns;
    close_interval(true);
    StepOutput out;
    // Labelled apart from the stale-state "safe" command: this one is expected at start-up.
    out.command = make_safe(t_ns, m.status == EstimateStatus::kInitializing ? "initializing" : "failed");
    out.has_tracking = false;
    return out;
  }
  last_state_ = m;
  last_stamp_ns_ = t_ns;
  have_state_ = true;
  safe_mode_ = false;
  if (!vtp_) restart_vtp(path_->nearest(m.pose.x, m.pose.y), t_ns);

  // The estimator's wind, ground velocity and airspeed (non-finite: unknown, as zeros).
  auto known = [](double v) { return std::isfinite(v) ? v : 0.0; };
  const Eigen::Vector2d ground_velocity =
      known(m.ground_speed) * Eigen::Vector2d(std::cos(known(m.course)), std::sin(known(m.course)));
  path::VtpState ref;
  if (progress_) {
    ref = progress_->advance(seconds(std::max<std::int64_t>(t_ns - progress_stamp_ns_, 0)), {m.pose.x, m.pose.y},
                             ground_velocity);
    progress_stamp_ns_ = std::max(progress_stamp_ns_, t_ns);
  } else {
    ref = vtp_->at(seconds(t_ns - vtp_t0_ns_));
  }
  const PlanarPose pose{m.pose.x, m.pose.y, heading};
  control::ControlContext ctx;
  ctx.vehicle = pose;
  ctx.vtp = ref.point;
  ctx.v_d = v_d_;
  ctx.path = &*path_;
  ctx.wind = Eigen::Vector2d(known(m.wind.x()), known(m.wind.y()));
  ctx.ground_velocity = ground_velocity;
  ctx.airspeed = known(m.v);
  ctx.u_bar = control::feedforward(params_.feedforward, *path_, ref.point, v_d_, ctx.wind, box_);
  if (params_.lag_lead > 0.0) {  // the law flies the led error; tracking reports the error as it is
    const control::LedMotion led = control::lead_motion(pose, ground_velocity, m.psi_rate, params_.lag_lead);
    ctx.vehicle = led.pose;
    ctx.ground_velocity = led.ground_velocity;
    ctx.vtp = progress_
                  ? path_->at(ref.point.s + progress_->rate({m.pose.x, m.pose.y}, ground_velocity) * params_.lag_lead)
                  : vtp_->at(seconds(t_ns - vtp_t0_ns_) + params_.lag_lead).point;
  }
  control::ControlCommand cmd = law_->compute(ctx);
  // What the law saw (the led error, with lag_lead) is what its IRL samples describe.
  const Eigen::Vector3d law_error = cmd.error;
  if (params_.lag_lead > 0.0) cmd.error = control::frenet_error(pose, ref.point);

  StepOutput out;
  if (!finite(cmd.u_v) || !finite(cmd.u_w)) {
    ++counters_.nonfinite_commands;
    out.command = make_safe(t_ns);
    out.command.episode(episode_);
    close_interval(true);
    return out;
  }
  if (!box_.contains(cmd.u_v, cmd.u_w)) {
    ++counters_.clipped_commands;  // a defect of the law: counted, and never sent outside the box
    cmd.u_v = std::clamp(cmd.u_v, box_.v_min, box_.v_max);
    cmd.u_w = std::clamp(cmd.u_w, -box_.w_max, box_.w_max);
    cmd.u_tilde = Eigen::Vector2d(cmd.u_v, cmd.u_w) - cmd.u_bar;
  }
  const control::FeedbackBounds bounds = control::feedback_bounds(cmd.u_bar, box_);
  // The yardstick every kind reports; the learned policy's own cost for its IRL samples.
  const double E_report = control::state_cost(cmd.error, tracking_cost_.Q);
  const double U_report = control::input_cost(cmd.u_tilde, bounds, tracking_cost_.r);
  const bool learning = params_.kind == control::ControllerKind::kIrl && policy_;
  double E = learning ? control::state_cost(law_error, policy_->cost.Q) : E_report;
  if (learning && params_.heading_rate_cost > 0.0)
    E += control::heading_rate_cost(known(m.psi_rate), cmd.u_bar.y(), params_.heading_rate_cost);
  const double U = learning ? control::input_cost(cmd.u_tilde, bounds, policy_->cost.r) : U_report;

  msg::ControlCommand& c = out.command;
  time::to_idl(t_ns, c.header().stamp());
  c.header().frame_id("body");
  time::to_idl(t_ns, c.state_stamp());
  c.u_v(cmd.u_v);
  c.u_w(cmd.u_w);
  c.controller(control::to_string(params_.kind));
  c.policy_version(policy_version());
  c.episode(episode_);
  c.safe_mode(false);

  msg::TrackingStatus& ts = out.tracking;
  time::to_idl(t_ns, ts.header().stamp());
  ts.header().frame_id("enu");
  ts.path_id(path_id_);
  ts.x_e(cmd.error.x());
  ts.y_e(cmd.error.y());
  ts.psi_e(cmd.error.z());
  ts.s(ref.point.s);
  ts.x_d(ref.point.x);
  ts.y_d(ref.point.y);
  ts.psi_d(ref.point.psi);
  ts.kappa_d(ref.point.kappa);
  ts.u_bar_v(cmd.u_bar.x());
  ts.u_bar_w(cmd.u_bar.y());
  ts.u_tilde_v(cmd.u_tilde.x());
  ts.u_tilde_w(cmd.u_tilde.y());
  ts.cost_rate(E_report + U_report);
  ts.end_reached(ref.end_reached);

  if (params_.kind == control::ControllerKind::kIrl && params_.publish_samples) {
    if (recomputing && sampler_.interval_open()) {  // a policy being swapped in: the open interval is dropped
      sampler_.abandon(true);
      ++counters_.dropped_intervals;
    }
    const learning::SamplerStep st = sampler_.step(t_ns, law_error, E, U, policy_version(), episode_);
    if (st.dropped) ++counters_.dropped_intervals;
    if (st.closed) {
      msg::IrlSample s;
      time::to_idl(t_ns, s.header().stamp());
      s.policy_version(st.closed->sample.policy_version);
      s.episode(st.closed->episode);
      s.sequence_number(++sequence_);
      for (int i = 0; i < 3; ++i) {
        s.e_start()[i] = st.closed->sample.e_start[i];
        s.e_end()[i] = st.closed->sample.e_end[i];
      }
      s.rho(st.closed->sample.rho);
      s.interval(st.closed->sample.interval);
      out.sample = s;
      ++counters_.samples;
    }
  }
  return out;
}

}  // namespace curvetrack::controller
