#include "path/progress_target.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace curvetrack::path {

ProgressTarget::ProgressTarget(Path path, ProgressTargetParams params, double s0)
    : path_(std::move(path)), params_(params)
{
  if (!std::isfinite(params_.gain) || !(params_.gain > 0.0))
    throw std::invalid_argument("progress target gain must be > 0 and finite, got " + std::to_string(params_.gain));
  if (!std::isfinite(params_.rate_max) || !(params_.rate_max > 0.0))
    throw std::invalid_argument("progress target rate_max must be > 0 and finite, got " +
                                std::to_string(params_.rate_max));
  restart(s0);
}

void ProgressTarget::restart(double s0)
{
  if (!std::isfinite(s0)) throw std::invalid_argument("progress target start s0 must be finite");
  if (!path_.closed() && (s0 < 0.0 || s0 > path_.length()))
    throw std::invalid_argument("progress target start s0 = " + std::to_string(s0) +
                                " m is outside the open path [0, " + std::to_string(path_.length()) + "] m");
  s0_ = path_.closed() ? path_.normalize(s0) : s0;
  s_ = s0_;
}

VtpState ProgressTarget::current() const
{
  VtpState state;
  state.travelled = s_ - s0_;
  const double length = path_.length();
  if (path_.closed())
    state.lap = static_cast<int>(std::min(std::floor(s_ / length), 2e9));
  else
    state.end_reached = s_ >= length;
  state.point = path_.at(s_);
  return state;
}

double ProgressTarget::rate(const Eigen::Vector2d& position, const Eigen::Vector2d& ground_velocity) const
{
  const PathPoint p = path_.at(s_);
  const Eigen::Vector2d tangent(std::cos(p.psi), std::sin(p.psi));
  const double along_speed = ground_velocity.dot(tangent);
  const double x_e = (position - Eigen::Vector2d(p.x, p.y)).dot(tangent);
  return std::clamp(along_speed + params_.gain * x_e, 0.0, params_.rate_max);
}

VtpState ProgressTarget::advance(double dt, const Eigen::Vector2d& position, const Eigen::Vector2d& ground_velocity)
{
  if (!(dt >= 0.0) || !std::isfinite(dt) || !position.allFinite() || !ground_velocity.allFinite()) return current();
  // The state is the vehicle at the end of the step: the law is taken at its start, where the vehicle
  // was v_t dt further back (taken at the end, the target would stay one step's travel ahead of it).
  const PathPoint p = path_.at(s_);
  const Eigen::Vector2d tangent(std::cos(p.psi), std::sin(p.psi));
  const double along_speed = ground_velocity.dot(tangent);
  const double x_e = (position - Eigen::Vector2d(p.x, p.y)).dot(tangent) - along_speed * dt;
  s_ += std::clamp(along_speed + params_.gain * x_e, 0.0, params_.rate_max) * dt;
  if (!path_.closed()) s_ = std::min(s_, path_.length());
  return current();
}

}  // namespace curvetrack::path
