#include "time/rate.hpp"

#include <cmath>
#include <stdexcept>

namespace curvetrack::time {

std::int64_t next_boundary_after(std::int64_t t_ns, std::int64_t period_ns)
{
  std::int64_t k = t_ns / period_ns;
  if (t_ns % period_ns != 0 && t_ns < 0) --k;  // floor
  return (k + 1) * period_ns;
}

Rate::Rate(Clock& clock, Duration period) : clock_(clock), period_(period)
{
  if (period.count() <= 0) throw std::invalid_argument("Rate: period must be > 0");
}

namespace {
Duration period_of(double hz)
{
  if (!(hz > 0.0) || !std::isfinite(hz)) throw std::invalid_argument("Rate: rate must be > 0 Hz and finite");
  return from_seconds(1.0 / hz);
}
}  // namespace

Rate::Rate(Clock& clock, double hz) : Rate(clock, period_of(hz)) {}

void Rate::anchor(const TimePoint& now)
{
  next_ = TimePoint(next_boundary_after(now.nanoseconds(), period_.count()), clock_.type());
  anchored_ = true;
}

bool Rate::sleep()
{
  while (true) {
    if (!clock_.wait_until_started()) return false;
    const TimePoint now = clock_.now();
    if (!anchored_ || now < next_ - period_) anchor(now);  // first sleep, or time went backwards
    if (now >= next_ + period_) {  // late by a full period or more: skip, keep the grid
      const std::int64_t missed = (now - next_).count() / period_.count();
      next_ = next_ + Duration(missed * period_.count());
      overruns_ += static_cast<std::uint64_t>(missed);
    }
    if (clock_.sleep_until(next_)) {
      next_ = next_ + period_;
      return true;
    }
    if (clock_.is_shutdown()) return false;
    anchored_ = false;  // sim time jumped backwards: re-anchor at the new time
  }
}

}  // namespace curvetrack::time
