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
  const auto& t = config_.turbulence;
  if (t.sigma_u > 0 || t.sigma_v > 0 || t.sigma_w > 0) gust_.emplace(t, config_.gust_step, config_.seed);
  reset(aircraft::Pose{});
}

void KinematicVehicle::reset(const aircraft::Pose& pose)
{
  if (!(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.z) && std::isfinite(pose.psi) &&
        std::isfinite(pose.airspeed)))
    throw std::invalid_argument("reset pose must be finite");
  pose_ = model::Pose{pose.x, pose.y, pose.psi};
  z_ = pose.z;
  time_ = 0.0;
  u_v_ = pose.airspeed;
  u_w_ = 0.0;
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
  pose_ = model_.step(pose_, v, w, dt);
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
  t.airspeed = u_v_;
  const Eigen::Vector3d wind = wind_enu();
  t.vx = u_v_ * std::cos(pose_.psi) + wind(0);
  t.vy = u_v_ * std::sin(pose_.psi) + wind(1);
  t.vz = 0.0;
  t.yaw_rate = u_w_;
  t.wind_x = wind(0);
  t.wind_y = wind(1);
  t.wind_z = wind(2);
  t.u_v = u_v_;
  t.u_w = u_w_;
  t.clipped_commands = limiter_.clipped();
  return t;
}

}  // namespace curvetrack::sim
