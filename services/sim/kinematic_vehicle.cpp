#include "sim/kinematic_vehicle.hpp"

#include <cmath>
#include <stdexcept>

#include "core/angles.hpp"

namespace curvetrack::sim {

KinematicVehicle::KinematicVehicle(KinematicVehicleConfig config)
    : config_(std::move(config)), limiter_(config_.box), steady_wind_(config_.steady_wind_enu)
{
  config_.turbulence.validate();
  if (!(std::isfinite(config_.gust_step) && config_.gust_step > 0))
    throw std::invalid_argument("gust_step must be finite and > 0");
  if (!steady_wind_.allFinite()) throw std::invalid_argument("steady wind must be finite");
  if (!(std::isfinite(config_.heading_rate_lag) && config_.heading_rate_lag >= 0 &&
        std::isfinite(config_.airspeed_lag) && config_.airspeed_lag >= 0))
    throw std::invalid_argument("heading_rate_lag and airspeed_lag must be finite and >= 0");
  const auto& t = config_.turbulence;
  if (t.sigma_u > 0 || t.sigma_v > 0 || t.sigma_w > 0) gust_.emplace(t, config_.gust_step, config_.seed);
  reset(aircraft::ResetState{});
}

void KinematicVehicle::reset(const aircraft::ResetState& state)
{
  const PlanarPose& pose = state.pose;
  if (!(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(state.z) && std::isfinite(pose.psi) &&
        std::isfinite(state.airspeed)))
    throw std::invalid_argument("reset pose must be finite");
  pose_ = pose;
  z_ = state.z;
  time_ = 0.0;
  u_v_ = v_ = state.airspeed;
  u_w_ = r_ = 0.0;
  // A new gust realisation per episode, a pure function of (seed, reset count) as the fixed wing does.
  if (gust_) gust_->reset(config_.seed + 0x9E3779B97F4A7C15ull * resets_);
  ++resets_;
}

Eigen::Vector3d KinematicVehicle::wind_enu() const
{
  Eigen::Vector3d w = steady_wind_;
  if (gust_) {
    // Gusts are in body axes (u forward, v right, w down); the body is level with yaw psi (ENU).
    const Eigen::Vector3d g = gust_->current();
    const double c = std::cos(pose_.psi), s = std::sin(pose_.psi);
    w += Eigen::Vector3d(g(0) * c + g(1) * s, g(0) * s - g(1) * c, -g(2));
  }
  return w;
}

void KinematicVehicle::step(double u_v, double u_w, double dt)
{
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("step dt must be finite and > 0");
  const auto [v, w] = limiter_.apply(u_v, u_w);
  u_v_ = v;
  u_w_ = w;
  // Wind held over the step (it varies on the gust scale length, far slower than a step).
  const Eigen::Vector3d wind = wind_enu();
  if (config_.heading_rate_lag > 0 || config_.airspeed_lag > 0) {
    // The lagged rates, exact over sub-steps of at most 5 ms; (46) with their sub-step means.
    const int n = std::max(1, static_cast<int>(std::ceil(dt / 0.005)));
    const double h = dt / n;
    auto follow = [h](double state, double target, double tau, double* mean) {
      if (!(tau > 0)) {
        *mean = target;
        return target;
      }
      const double a = std::exp(-h / tau);
      const double next = target + (state - target) * a;
      *mean = target + (state - target) * tau / h * (1.0 - a);  // exact mean over the sub-step
      return next;
    };
    for (int i = 0; i < n; ++i) {
      double v_mean = 0.0, r_mean = 0.0;
      v_ = follow(v_, v, config_.airspeed_lag, &v_mean);
      r_ = follow(r_, w, config_.heading_rate_lag, &r_mean);
      pose_ = model_.step(pose_, v_mean, r_mean, h);
    }
  } else {
    v_ = v;
    r_ = w;
    pose_ = model_.step(pose_, v, w, dt);
  }
  pose_.x += wind(0) * dt;
  pose_.y += wind(1) * dt;
  if (gust_) {
    const int n = std::max(1, static_cast<int>(std::lround(dt / config_.gust_step)));
    for (int i = 0; i < n; ++i) gust_->step();
  }
  time_ += dt;
}

aircraft::TruthState KinematicVehicle::truth() const
{
  aircraft::TruthState t;
  t.time = time_;
  t.x = pose_.x;
  t.y = pose_.y;
  t.z = z_;
  t.psi = wrap_angle(pose_.psi);
  t.airspeed = v_;
  const Eigen::Vector3d wind = wind_enu();
  t.vx = v_ * std::cos(pose_.psi) + wind(0);
  t.vy = v_ * std::sin(pose_.psi) + wind(1);
  t.vz = 0.0;
  t.yaw_rate = r_;
  t.wind_x = wind(0);
  t.wind_y = wind(1);
  t.wind_z = wind(2);
  t.u_v = u_v_;
  t.u_w = u_w_;
  t.clipped_commands = limiter_.clipped();
  return t;
}

}  // namespace curvetrack::sim
