#include "control/feedforward.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace curvetrack::control {

Eigen::Vector2d feedforward(double v_d, double kappa_d) { return {v_d, v_d * kappa_d}; }

void FeedforwardParams::validate() const
{
  if (!(std::isfinite(preview) && preview >= 0.0 && preview <= 10.0))
    throw std::invalid_argument("feedforward: preview must be in [0, 10] s");
  if (!(std::isfinite(speed_margin) && speed_margin >= 0.0))
    throw std::invalid_argument("feedforward: speed_margin must be >= 0 m/s");
  if (!(std::isfinite(rate_margin) && rate_margin >= 0.0))
    throw std::invalid_argument("feedforward: rate_margin must be >= 0 rad/s");
}

FeedforwardMode parse_feedforward_mode(const std::string& name)
{
  if (name == "paper") return FeedforwardMode::kPaper;
  if (name == "wind_aware") return FeedforwardMode::kWindAware;
  throw std::invalid_argument("feedforward: expected paper or wind_aware, got '" + name + "'");
}

const char* to_string(FeedforwardMode mode) { return mode == FeedforwardMode::kWindAware ? "wind_aware" : "paper"; }

Eigen::Vector2d feedforward(const FeedforwardParams& p, const path::Path& path, const path::PathPoint& vtp, double v_d,
                            const Eigen::Vector2d& wind, const InputBox& box)
{
  const double kappa = p.preview > 0.0 ? path.at(vtp.s + v_d * p.preview).kappa : vtp.kappa;
  if (p.mode == FeedforwardMode::kPaper) return feedforward(v_d, kappa);
  const Eigen::Vector2d tangent(std::cos(vtp.psi), std::sin(vtp.psi));
  const double u_v = (v_d * tangent - wind).norm();
  // v_d - w.t is the air speed along the track; a tail wind beyond v_d leaves no turn to command.
  const double along = std::max(v_d - wind.dot(tangent), 0.1 * v_d);
  const double u_w = kappa * v_d * v_d / along;
  const double w_room = std::max(box.w_max - p.rate_margin, 0.0);
  return {std::clamp(u_v, std::min(box.v_min + p.speed_margin, 0.5 * (box.v_min + box.v_max)),
                     std::max(box.v_max - p.speed_margin, 0.5 * (box.v_min + box.v_max))),
          std::clamp(u_w, -w_room, w_room)};
}

FeedbackBounds feedback_bounds(const Eigen::Vector2d& u_bar, const InputBox& box)
{
  FeedbackBounds b;
  for (int j = 0; j < 2; ++j) {
    b.below[j] = u_bar[j] - box.u_min(j);
    b.above[j] = box.u_max(j) - u_bar[j];
    b.u_min[j] = box.u_min(j);
    b.u_max[j] = box.u_max(j);
  }
  return b;
}

}  // namespace curvetrack::control
