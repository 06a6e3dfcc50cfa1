#include "time/stepper.hpp"

#include <stdexcept>

#include "time/rate.hpp"

namespace curvetrack::time {

Stepper::Stepper(SimClock& clock, Duration period, StepFunction step, std::uint64_t max_catch_up)
    : period_(period), step_(std::move(step)), max_catch_up_(max_catch_up)
{
  if (period.count() <= 0) throw std::invalid_argument("Stepper: period must be > 0");
  if (!step_) throw std::invalid_argument("Stepper: empty step function");
  if (max_catch_up == 0) throw std::invalid_argument("Stepper: max_catch_up must be >= 1");
  // Read now() before registering: a set_time in between is not lost, because the next
  // callback steps every boundary since last_boundary_.
  const TimePoint now = clock.now();
  if (now.is_valid()) {
    last_boundary_ = next_boundary_after(now.nanoseconds(), period_.count()) - period_.count();
    have_last_ = true;
  }
  subscription_ = clock.on_advance([this](const TimePoint& t, const TimePoint& previous) { on_advance(t, previous); });
}

void Stepper::on_advance(const TimePoint& now, const TimePoint& previous)
{
  const std::int64_t p = period_.count();
  const std::int64_t latest = next_boundary_after(now.nanoseconds(), p) - p;  // latest boundary <= now
  const bool restart = !have_last_ || !previous.is_valid() || now < previous;
  if (restart) {
    have_last_ = true;
    last_boundary_ = latest;
    steps_.fetch_add(1);
    step_(TimePoint(latest, ClockType::Sim));
    return;
  }
  if (latest <= last_boundary_) return;
  const std::uint64_t crossed = static_cast<std::uint64_t>((latest - last_boundary_) / p);
  std::int64_t first = last_boundary_ + p;
  if (crossed > max_catch_up_) {
    skipped_.fetch_add(crossed - 1);
    first = latest;
  }
  for (std::int64_t b = first; b <= latest; b += p) {
    last_boundary_ = b;
    steps_.fetch_add(1);
    step_(TimePoint(b, ClockType::Sim));
  }
}

}  // namespace curvetrack::time
