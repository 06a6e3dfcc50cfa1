#include "control/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/feedforward.hpp"
#include "core/angles.hpp"

namespace curvetrack::control {

namespace {

void require(bool ok, const char* what)
{
  if (!ok) throw std::invalid_argument(what);
}

double saturate(double u, double lo, double hi) { return std::min(hi, std::max(lo, u)); }

void check_box(const InputBox& box)
{
  if (const std::string why = box.validation_error(); !why.empty()) throw std::invalid_argument(why);
}

const path::Path& require_path(const ControlContext& c, const char* who)
{
  if (!c.path) throw std::invalid_argument(std::string(who) + ": the controller needs the reference path");
  return *c.path;
}

// Nearest arc length, searched locally around the previous one when there is one.
double nearest_s(const path::Path& path, const PlanarPose& v, bool& has_hint, double& hint, double window)
{
  hint = has_hint ? path.nearest(v.x, v.y, hint, window) : path.nearest(v.x, v.y);
  has_hint = true;
  return hint;
}

// Fill the common fields: Frenet error at the VTP, feed-forward, feedback part.
ControlCommand finish(const ControlContext& c, double u_v, double u_w)
{
  ControlCommand out;
  out.error = frenet_error(c.vehicle, c.vtp);
  out.u_v = u_v;
  out.u_w = u_w;
  out.u_bar = c.u_bar;
  out.u_tilde = Eigen::Vector2d(u_v, u_w) - out.u_bar;
  return out;
}

double speed_hold(const SpeedHoldParams& p, const ControlContext& c, const InputBox& box)
{
  const double x_e = frenet_error(c.vehicle, c.vtp).x();
  return saturate(c.u_bar.x() - p.k_speed * x_e, box.v_min, box.v_max);
}

}  // namespace

void PlosParams::validate() const
{
  require(look_ahead > 0.0 && std::isfinite(look_ahead), "plos: look_ahead must be > 0");
  require(k_heading >= 0.0 && std::isfinite(k_heading), "plos: k_heading must be >= 0");
  require(k_cross >= 0.0 && std::isfinite(k_cross), "plos: k_cross must be >= 0");
  require(search_window > 0.0, "plos: search_window must be > 0");
  require(speed.k_speed >= 0.0 && std::isfinite(speed.k_speed), "plos: k_speed must be >= 0");
}

PlosController::PlosController(PlosParams params, InputBox box) : params_(params), box_(box)
{
  params_.validate();
  check_box(box_);
}

ControlCommand PlosController::compute(const ControlContext& c)
{
  const path::Path& path = require_path(c, "plos");
  const double s = nearest_s(path, c.vehicle, has_hint_, s_hint_, params_.search_window);
  const path::PathPoint near = path.at(s);
  const path::PathPoint ahead = path.at(s + params_.look_ahead);
  const double theta_d = std::atan2(ahead.y - c.vehicle.y, ahead.x - c.vehicle.x);
  // + = right of the path
  const double d = std::sin(near.psi) * (c.vehicle.x - near.x) - std::cos(near.psi) * (c.vehicle.y - near.y);
  const double u_w = params_.k_heading * wrap_angle(theta_d - c.vehicle.psi) + params_.k_cross * d;
  return finish(c, speed_hold(params_.speed, c, box_), saturate(u_w, -box_.w_max, box_.w_max));
}

void NlglParams::validate() const
{
  require(period > 0.0 && std::isfinite(period), "nlgl: period must be > 0");
  require(damping > 0.0 && std::isfinite(damping), "nlgl: damping must be > 0");
  require(search_window > 0.0, "nlgl: search_window must be > 0");
  require(speed.k_speed >= 0.0 && std::isfinite(speed.k_speed), "nlgl: k_speed must be >= 0");
}

NlglController::NlglController(NlglParams params, InputBox box) : params_(params), box_(box)
{
  params_.validate();
  check_box(box_);
}

ControlCommand NlglController::compute(const ControlContext& c)
{
  const path::Path& path = require_path(c, "nlgl");
  const double V = c.v_d;
  const double L1 = params_.damping * params_.period * V / kPi;
  const double s_near = nearest_s(path, c.vehicle, has_hint_, s_hint_, params_.search_window);
  auto distance = [&](double s) {
    const path::PathPoint p = path.at(s);
    return std::hypot(p.x - c.vehicle.x, p.y - c.vehicle.y);
  };
  double s_target = s_near;  // fallback: the path is farther than L1
  if (distance(s_near) < L1) {
    // March ahead to the first point at distance >= L1, then bisect the crossing.
    const double step = std::max(1.0, L1 / 20.0);
    double lo = s_near, hi = s_near;
    bool found = false;
    for (double walked = 0.0; walked < 3.0 * L1 + step; walked += step) {
      hi = s_near + walked;
      if (!path.closed() && hi >= path.length()) { hi = path.length(); found = distance(hi) >= L1; break; }
      if (distance(hi) >= L1) { found = true; break; }
      lo = hi;
    }
    if (found) {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (distance(mid) >= L1 ? hi : lo) = mid;
      }
      s_target = hi;
    } else {
      s_target = hi;  // end of an open path inside the circle: aim at it
    }
  }
  const path::PathPoint target = path.at(s_target);
  const double eta = wrap_angle(std::atan2(target.y - c.vehicle.y, target.x - c.vehicle.x) - c.vehicle.psi);
  const double gain = 4.0 * params_.damping * params_.damping;
  const double u_w = gain * V * std::sin(eta) / L1;
  return finish(c, speed_hold(params_.speed, c, box_), saturate(u_w, -box_.w_max, box_.w_max));
}

void BacksteppingParams::validate() const
{
  require(k_x >= 0.0 && std::isfinite(k_x), "bs: k_x must be >= 0");
  require(k_psi >= 0.0 && std::isfinite(k_psi), "bs: k_psi must be >= 0");
  require(k_y >= 0.0 && std::isfinite(k_y), "bs: k_y must be >= 0");
}

BacksteppingController::BacksteppingController(BacksteppingParams params, InputBox box) : params_(params), box_(box)
{
  params_.validate();
  check_box(box_);
}

ControlCommand BacksteppingController::compute(const ControlContext& c)
{
  const double dx = c.vtp.x - c.vehicle.x, dy = c.vtp.y - c.vehicle.y;
  const double co = std::cos(c.vehicle.psi), si = std::sin(c.vehicle.psi);
  const double e_x = co * dx + si * dy;
  const double e_y = -si * dx + co * dy;
  const double e_psi = wrap_angle(c.vtp.psi - c.vehicle.psi);
  // The feed-forward in place of Kanayama's (v_d, w_d): the same with the paper's.
  const double u_v = c.u_bar.x() * std::cos(e_psi) + params_.k_x * e_x;
  const double u_w = c.u_bar.y() + c.v_d * (params_.k_y * e_y + params_.k_psi * std::sin(e_psi));
  return finish(c, saturate(u_v, box_.v_min, box_.v_max), saturate(u_w, -box_.w_max, box_.w_max));
}

void NpfgControllerParams::validate() const
{
  guidance.validate();
  require(search_window > 0.0, "npfg: search_window must be > 0");
  require(speed.k_speed >= 0.0 && std::isfinite(speed.k_speed), "npfg: k_speed must be >= 0");
}

NpfgController::NpfgController(NpfgControllerParams params, InputBox box) : params_(params), box_(box)
{
  params_.validate();
  check_box(box_);
}

ControlCommand NpfgController::compute(const ControlContext& c)
{
  const path::Path& path = require_path(c, "npfg");
  const double s = nearest_s(path, c.vehicle, has_hint_, s_hint_, params_.search_window);
  const path::PathPoint near = path.at(s);
  NpfgInput in;
  in.path_tangent = Eigen::Vector2d(std::cos(near.psi), std::sin(near.psi));
  in.track_error = -std::sin(near.psi) * (c.vehicle.x - near.x) + std::cos(near.psi) * (c.vehicle.y - near.y);
  in.curvature = near.kappa;
  in.wind = c.wind;
  // Without an estimate of the ground velocity (the kinematic model flown offline), the air
  // velocity along the flown angle at the commanded speed.
  const double v_a = c.airspeed > 0.0 ? c.airspeed : c.u_bar.x();
  in.ground_velocity = c.ground_velocity.squaredNorm() > 0.0
                           ? c.ground_velocity
                           : Eigen::Vector2d(v_a * std::cos(c.vehicle.psi), v_a * std::sin(c.vehicle.psi)) + c.wind;
  const double u_v = speed_hold(params_.speed, c, box_);
  in.airspeed_nominal = u_v;
  in.airspeed_max = box_.v_max;
  const NpfgOutput g = npfg_guidance(in, params_.guidance);
  // Coordinated turn: a = v_a psi'. More airspeed only where the wind makes the bearing infeasible.
  const double u_w = g.lateral_acceleration / std::max(v_a, 1.0);
  return finish(c, saturate(std::max(u_v, g.airspeed_reference), box_.v_min, box_.v_max),
                saturate(u_w, -box_.w_max, box_.w_max));
}

}  // namespace curvetrack::control
