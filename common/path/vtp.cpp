#include "path/vtp.hpp"

#include <cmath>
#include <utility>
#include <stdexcept>
#include <string>

namespace curvetrack::path {

VirtualTargetPoint::VirtualTargetPoint(Path path, double v_d, double s0, double t0) : path_(std::move(path)), v_d_(v_d)
{
  if (!std::isfinite(v_d) || !(v_d > 0.0)) {
    throw std::invalid_argument("VTP speed v_d must be > 0 and finite, got " + std::to_string(v_d));
  }
  restart(s0, t0);
}

void VirtualTargetPoint::restart(double s0, double t0)
{
  if (!std::isfinite(s0) || !std::isfinite(t0)) throw std::invalid_argument("VTP start s0 and t0 must be finite");
  if (!path_.closed() && (s0 < 0.0 || s0 > path_.length())) {
    throw std::invalid_argument("VTP start s0 = " + std::to_string(s0) + " m is outside the open path [0, " +
                                std::to_string(path_.length()) + "] m");
  }
  s0_ = path_.closed() ? path_.normalize(s0) : s0;
  t0_ = t0;
}

VtpState VirtualTargetPoint::at(double t) const
{
  if (!std::isfinite(t)) throw std::invalid_argument("VTP time must be finite");
  VtpState state;
  state.travelled = v_d_ * (t - t0_);
  const double s = s0_ + state.travelled;
  const double length = path_.length();
  if (path_.closed()) {
    const double lap = std::floor(s / length);
    state.lap = lap > 2e9 ? 2000000000 : (lap < -2e9 ? -2000000000 : static_cast<int>(lap));  // no UB after years
  } else {
    state.end_reached = s >= length;
  }
  state.point = path_.at(s);  // wraps (closed) or clamps (open)
  return state;
}

}  // namespace curvetrack::path
