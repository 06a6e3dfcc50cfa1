#include "learning/irl_sampler.hpp"

#include <algorithm>
#include <stdexcept>

#include "time/time_point.hpp"

namespace curvetrack::learning {

namespace {
constexpr std::int64_t kStampSlackNs = 1000;  // stamps rounded to the nanosecond must not miss a boundary
}

void IrlSamplerParams::validate() const
{
  if (interval_ns <= 0) throw std::invalid_argument("IRL sample interval must be > 0");
  if (spacing_ns < 0) throw std::invalid_argument("IRL sample spacing must be >= 0");
  if (max_step_gap_ns <= 0) throw std::invalid_argument("IRL max step gap must be > 0");
}

IrlSampler::IrlSampler(IrlSamplerParams params) : params_(params) { params_.validate(); }

SamplerStep IrlSampler::step(std::int64_t t_ns, const Eigen::Vector3d& error, double state_cost, double input_cost,
                             std::uint32_t version, std::uint32_t episode)
{
  SamplerStep out;
  if (open_) {
    const std::int64_t dt_ns = t_ns - previous_ns_;
    if (dt_ns <= 0 || dt_ns > params_.max_step_gap_ns || version != version_ || episode != episode_) {
      out.dropped = abandon(true);
    } else {
      const double dt = time::to_seconds(dt_ns);
      rho_ += 0.5 * (previous_state_cost_ + state_cost) * dt + previous_input_cost_ * dt;
      if (t_ns - start_ns_ >= params_.interval_ns - kStampSlackNs) {
        ClosedInterval c;
        c.sample.policy_version = version_;
        c.sample.e_start = start_error_;
        c.sample.e_end = error;
        c.sample.rho = rho_;
        c.sample.interval = time::to_seconds(t_ns - start_ns_);
        c.episode = episode_;
        out.closed = c;
        open_ = false;
        next_start_ns_ = start_ns_ + std::max(params_.interval_ns, params_.spacing_ns);
        have_schedule_ = true;
      }
    }
  }
  if (!open_ && (!have_schedule_ || t_ns >= next_start_ns_ - kStampSlackNs)) {
    open_ = true;
    start_ns_ = t_ns;
    start_error_ = error;
    rho_ = 0.0;
    version_ = version;
    episode_ = episode;
  }
  previous_ns_ = t_ns;
  previous_state_cost_ = state_cost;
  previous_input_cost_ = input_cost;
  return out;
}

bool IrlSampler::abandon(bool restart_schedule)
{
  const bool was_open = open_;
  open_ = false;
  if (restart_schedule) have_schedule_ = false;
  return was_open;
}

}  // namespace curvetrack::learning
