#include "learning/closed_loop.hpp"

#include <cmath>
#include <stdexcept>

#include "core/angles.hpp"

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
  const long interval_steps = st.sample_interval > 0.0 ? std::lround(st.sample_interval / st.dt) : 0;
  const long spacing_steps = std::max(interval_steps, std::lround(st.sample_spacing / st.dt));
  const bool closed = path_.closed();
  const double length = path_.length();

  auto vtp_at = [&](double t, bool& at_end) {
    double s = st.s0 + st.v_d * t;
    at_end = !closed && s >= length;
    return path_.at(s);
  };
  bool at_end = false;
  path::PathPoint vtp = vtp_at(0.0, at_end);
  control::VehiclePose pose_c = control::pose_from_error(st.e0, vtp);
  model::Pose pose{pose_c.x, pose_c.y, pose_c.psi};

  if (st.record) out.rows.reserve(static_cast<std::size_t>(steps));
  // IRL sample bookkeeping: the open interval's start error, start step and running integral.
  bool sampling = false;
  long sample_start_step = 0;
  long next_sample_step = 0;
  Eigen::Vector3d sample_start_error = Eigen::Vector3d::Zero();
  double sample_rho = 0.0;

  double t = 0.0;
  double airspeed = st.v_d;  // what the vehicle flies: the last command (no lag in (46))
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
    if (std::abs(e.x()) > st.cut_radius || std::abs(e.y()) > st.cut_radius) {
      out.cut = true;
      break;
    }
    if (std::abs(e.y()) >= st.y_tolerance) out.last_off_path = t;
    out.max_position_error = std::max(out.max_position_error, std::max(std::abs(e.x()), std::abs(e.y())));
    if (!controller.box().contains(cmd.u_v, cmd.u_w)) ++out.outside_box;

    const control::FeedbackBounds bounds = control::feedback_bounds(cmd.u_bar, controller.box());
    const double U = control::input_cost(cmd.u_tilde, bounds, st.cost.r);
    const double E0 = control::state_cost(e, st.cost.Q);

    if (interval_steps > 0 && !sampling && k >= next_sample_step) {
      sampling = true;
      sample_start_step = k;
      sample_start_error = e;
      sample_rho = 0.0;
    }

    const model::Pose next = model_.step(pose, cmd.u_v, cmd.u_w, st.dt);
    // E at the end of the step, for the trapezoid (U is constant over the step: zero-order hold).
    bool end_flag = false;
    const path::PathPoint vtp_next = vtp_at(t + st.dt, end_flag);
    const Eigen::Vector3d e_next = control::frenet_error({next.x, next.y, next.psi}, vtp_next);
    const double E1 = control::state_cost(e_next, st.cost.Q);
    const double step_cost = 0.5 * (E0 + E1) * st.dt + U * st.dt;
    if (t < st.cost_horizon) out.cost += step_cost * std::min(1.0, (st.cost_horizon - t) / st.dt);

    if (st.record)
      out.rows.push_back({t, pose.x, pose.y, wrap_angle(pose.psi), vtp.s, vtp.x, vtp.y, vtp.psi, vtp.kappa, e.x(), e.y(), e.z(), cmd.u_v,
                          cmd.u_w, E0 + U});
    if (sampling) {
      sample_rho += step_cost;
      if (k + 1 - sample_start_step == interval_steps) {
        IrlSample s;
        s.policy_version = st.policy_version;
        s.e_start = sample_start_error;
        s.e_end = e_next;
        s.rho = sample_rho;
        s.interval = st.sample_interval;
        out.samples.push_back(s);
        sampling = false;
        next_sample_step = sample_start_step + spacing_steps;
      }
    }
    pose = next;
    t += st.dt;
  }
  out.duration = out.cut ? t : steps * st.dt;
  bool dummy = false;
  out.final_error = control::frenet_error({pose.x, pose.y, pose.psi}, vtp_at(out.duration, dummy));
  return out;
}

}  // namespace curvetrack::learning
