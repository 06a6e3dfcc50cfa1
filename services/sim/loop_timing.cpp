#include "sim/loop_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace curvetrack::sim {

LoopTiming::LoopTiming(std::size_t vehicles)
    : last_answered_(vehicles, std::numeric_limits<std::int64_t>::min()), missed_(vehicles, 0), bins_(kBins + 1, 0)
{
  steps_.fill({std::numeric_limits<std::int64_t>::min(), 0});
}

void LoopTiming::step_published(std::int64_t stamp_ns, std::int64_t wall_ns)
{
  std::lock_guard<std::mutex> lock(mutex_);
  steps_[next_] = {stamp_ns, wall_ns};
  next_ = (next_ + 1) % kRememberedSteps;
}

void LoopTiming::command_arrived(std::size_t vehicle, std::int64_t state_stamp_ns, std::int64_t wall_ns)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (vehicle >= last_answered_.size() || state_stamp_ns <= last_answered_[vehicle]) return;
  const auto step =
      std::find_if(steps_.begin(), steps_.end(), [&](const auto& s) { return s.first == state_stamp_ns; });
  if (step == steps_.end()) return;
  last_answered_[vehicle] = state_stamp_ns;
  const std::int64_t latency = std::max<std::int64_t>(0, wall_ns - step->second);
  ++bins_[std::min(kBins, static_cast<std::size_t>(latency / kBinNs))];
  ++samples_;
  max_ns_ = std::max(max_ns_, latency);
}

void LoopTiming::step_flown(std::size_t vehicle, bool answered)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!answered && vehicle < missed_.size()) ++missed_[vehicle];
}

std::uint64_t LoopTiming::samples() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

std::uint64_t LoopTiming::missed(std::size_t vehicle) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return missed_.at(vehicle);
}

double LoopTiming::percentile_ms(double p) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (samples_ == 0) return std::nan("");
  const auto rank =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(p / 100.0 * static_cast<double>(samples_))));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= rank)  // the bin's top, never above the largest seen
      return std::min(static_cast<double>((static_cast<std::int64_t>(i) + 1) * kBinNs) * 1e-6, max_ms_locked());
  }
  return max_ms_locked();
}

double LoopTiming::max_ms() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return max_ms_locked();
}

double LoopTiming::max_ms_locked() const { return samples_ == 0 ? std::nan("") : static_cast<double>(max_ns_) * 1e-6; }

std::uint64_t LoopTiming::missed() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return std::accumulate(missed_.begin(), missed_.end(), std::uint64_t{0});
}

}  // namespace curvetrack::sim
