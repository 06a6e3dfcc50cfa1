// Steps a lockstep service by sim time: step(boundary) runs once for every boundary k * period
// that /clock crosses, in the thread that calls SimClock::set_time (the /clock subscription), so
// a controller does exactly one control step per sim step:
//
//   time::Stepper stepper(sim_clock, std::chrono::milliseconds(20), [&](time::TimePoint t) { control_step(t); });
//
// The first /clock message (or the first after a backward jump) steps once at the latest boundary
// at or before it; a Stepper made on a running clock starts with the next boundary. When one
// set_time crosses more than max_catch_up boundaries, only the last is stepped and the rest are
// counted in skipped(). step must not call set_time on the same clock.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "time/clock.hpp"

namespace curvetrack::time {

class Stepper {
 public:
  using StepFunction = std::function<void(const TimePoint& boundary)>;

  // Throws std::invalid_argument for a period <= 0, an empty step or max_catch_up == 0.
  Stepper(SimClock& clock, Duration period, StepFunction step, std::uint64_t max_catch_up = 100);
  // Unregisters; waits for a running step to finish.
  ~Stepper() = default;
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  Duration period() const { return period_; }
  std::uint64_t steps() const { return steps_.load(); }
  std::uint64_t skipped() const { return skipped_.load(); }

 private:
  void on_advance(const TimePoint& now, const TimePoint& previous);

  Duration period_;
  StepFunction step_;
  std::uint64_t max_catch_up_;
  bool have_last_ = false;       // touched only in the (serialized) advance callback and the constructor
  std::int64_t last_boundary_ = 0;
  std::atomic<std::uint64_t> steps_{0};
  std::atomic<std::uint64_t> skipped_{0};
  SimClock::Subscription subscription_;  // last: unregistered first on destruction
};

}  // namespace curvetrack::time
