#include "learning/closed_loop.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/angles.hpp"
#include "learning/irl_sampler.hpp"
#include "time/time_point.hpp"

namespace curvetrack::learning {

void EpisodeSettings::validate() const
{
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("episode: ") + what);
  };
  require(dt > 0.0 && std::isfinite(dt), "dt must be finite and > 0");
  require(duration > 0.0 && std::isfinite(duration), "duration must be finite and > 0");
  require(v_d > 0.0 && std::isfinite(v_d), "v_d must be finite and > 0");
  require(std::isfinite(s0), "s0 must be finite");
  require(e0.allFinite(), "initial error must be finite");
  require(cut_radius > 0.0, "cut_radius must be > 0");
  require(y_tolerance > 0.0, "y_tolerance must be > 0");
  require(sample_interval >= 0.0 && std::isfinite(sample_interval), "sample_interval must be >= 0");
  if (sample_interval > 0.0) {
    const double steps = sample_interval / dt;
    require(std::abs(steps - std::round(steps)) < 1e-6 && std::round(steps) >= 1, "sample_interval must be a positive multiple of dt");
  }
  require(sample_spacing >= 0.0 && std::isfinite(sample_spacing), "sample_spacing must be >= 0");
  require(heading_rate_cost >= 0.0 && std::isfinite(heading_rate_cost), "heading_rate_cost must be finite and >= 0");
  if (const std::string why = cost.validation_error(); !why.empty()) throw std::invalid_argument("episode: " + why);
  feedforward.validate();
}

EpisodeRunner::EpisodeRunner(const path::Path& path, model::KinematicModel model) : path_(path), model_(model) {}

EpisodeResult EpisodeRunner::run(control::Controller& controller, const EpisodeSettings& st) const
{
  st.validate();
  controller.reset();
  EpisodeResult out;
  const long steps = std::lround(std::floor(st.duration / st.dt + 1e-9));
  const bool closed = path_.closed();
  const double length = path_.length();

  auto vtp_at = [&](double t, bool& at_end) {
    double s = st.s0 + st.v_d * t;
    at_end = !closed && s >= length;
    return path_.at(s);
  };
  bool at_end = false;
  path::PathPoint vtp = vtp_at(0.0, at_end);
  PlanarPose pose_c = control::pose_from_error(st.e0, vtp);
  PlanarPose pose{pose_c.x, pose_c.y, pose_c.psi};

  if (st.record) out.rows.reserve(static_cast<std::size_t>(steps));
  // IRL samples: the one integrator of rho, shared with the onboard controller.
  std::optional<IrlSampler> sampler;
  if (st.sample_interval > 0.0) {
    sampler.emplace(IrlSamplerParams{time::seconds_to_nanoseconds(st.sample_interval),
                                     time::seconds_to_nanoseconds(st.sample_spacing)});
  }
  const std::int64_t dt_ns = time::seconds_to_nanoseconds(st.dt);
  auto sample_step = [&](long k, const Eigen::Vector3d& e, double E, double U) {
    if (!sampler) return;
    const SamplerStep s = sampler->step(k * dt_ns, e, E, U, st.policy_version, 0);
    if (s.closed) out.samples.push_back(s.closed->sample);
  };

  double t = 0.0;
  double airspeed = st.v_d;  // what the vehicle flies: the last command (no lag in (46))
  double heading_rate = 0.0;  // the heading rate it arrives at a step with: the last command
  auto rate_cost = [&](double rate, double u_bar_w) {
    return st.heading_rate_cost > 0.0 ? control::heading_rate_cost(rate, u_bar_w, st.heading_rate_cost) : 0.0;
  };
  for (long k = 0; k < steps; ++k) {
    t = k * st.dt;
    vtp = vtp_at(t, at_end);
    if (at_end) out.path_end = true;
    control::ControlContext ctx;
    ctx.vehicle = {pose.x, pose.y, pose.psi};
    ctx.vtp = vtp;
    ctx.v_d = st.v_d;
    ctx.path = &path_;
    ctx.u_bar = control::feedforward(st.feedforward, path_, vtp, st.v_d, Eigen::Vector2d::Zero(), controller.box());
    ctx.airspeed = airspeed;
    ctx.ground_velocity = Eigen::Vector2d(airspeed * std::cos(pose.psi), airspeed * std::sin(pose.psi));
    const control::ControlCommand cmd = controller.compute(ctx);
    airspeed = cmd.u_v;
    const Eigen::Vector3d e = cmd.error;
    const control::FeedbackBounds bounds = control::feedback_bounds(cmd.u_bar, controller.box());
    const double U = control::input_cost(cmd.u_tilde, bounds, st.cost.r);
    const double E0 = control::state_cost(e, st.cost.Q) + rate_cost(heading_rate, cmd.u_bar.y());
    // The interval ending at this step closes with this step's error, as the controller's does.
    sample_step(k, e, E0, U);
    if (std::abs(e.x()) > st.cut_radius || std::abs(e.y()) > st.cut_radius) {
      out.cut = true;
      break;
    }
    if (std::abs(e.y()) >= st.y_tolerance) out.last_off_path = t;
    out.max_position_error = std::max(out.max_position_error, std::max(std::abs(e.x()), std::abs(e.y())));
    if (!controller.box().contains(cmd.u_v, cmd.u_w)) ++out.outside_box;

    const PlanarPose next = model_.step(pose, cmd.u_v, cmd.u_w, st.dt);
    // E at the end of the step, for the trapezoid (U is constant over the step: zero-order hold).
    bool end_flag = false;
    const path::PathPoint vtp_next = vtp_at(t + st.dt, end_flag);
    const Eigen::Vector3d e_next = control::frenet_error({next.x, next.y, next.psi}, vtp_next);
    double E1 = control::state_cost(e_next, st.cost.Q);
    if (st.heading_rate_cost > 0.0) {
      const Eigen::Vector2d u_bar_next =
          control::feedforward(st.feedforward, path_, vtp_next, st.v_d, Eigen::Vector2d::Zero(), controller.box());
      E1 += rate_cost(cmd.u_w, u_bar_next.y());
    }
    const double step_cost = 0.5 * (E0 + E1) * st.dt + U * st.dt;
    if (t < st.cost_horizon) out.cost += step_cost * std::min(1.0, (st.cost_horizon - t) / st.dt);

    if (st.record)
      out.rows.push_back({t, pose.x, pose.y, wrap_angle(pose.psi), vtp.s, vtp.x, vtp.y, vtp.psi, vtp.kappa, e.x(),
                          e.y(), e.z(), cmd.u_v, cmd.u_w, E0 + U});
    pose = next;
    heading_rate = cmd.u_w;
    t += st.dt;
  }
  out.duration = out.cut ? t : steps * st.dt;
  bool dummy = false;
  out.final_error = control::frenet_error({pose.x, pose.y, pose.psi}, vtp_at(out.duration, dummy));
  // The interval that ends with the run closes on the final error (no command follows it).
  if (!out.cut) {
    const Eigen::Vector2d u_bar_end = control::feedforward(st.feedforward, path_, vtp_at(out.duration, dummy), st.v_d,
                                                           Eigen::Vector2d::Zero(), controller.box());
    sample_step(steps, out.final_error,
                control::state_cost(out.final_error, st.cost.Q) + rate_cost(heading_rate, u_bar_end.y()), 0.0);
  }
  return out;
}

}  // namespace curvetrack::learning
