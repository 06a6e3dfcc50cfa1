// A fixed-rate loop on any clock, like rclcpp::Rate:
//
//   time::Rate rate(*clock, std::chrono::milliseconds(20));   // or Rate(*clock, 50.0 /* Hz */)
//   while (rate.sleep()) step();                               // false once the clock shuts down
//
// Wake-ups sit on the grid k * period of the clock's time (on sim time: the same steps in every
// run, whenever the service started). A loop late by less than a period catches up at once; a
// loop late by more skips the missed boundaries (counted in overruns()) instead of bursting.
// On a sim clock, the first sleep waits for the first /clock message, and a backward time jump
// (sim reset) re-anchors the grid at the new time.
#pragma once

#include <cstdint>

#include "time/clock.hpp"

namespace curvetrack::time {

class Rate {
 public:
  // Throws std::invalid_argument for a period <= 0 or a rate that is not positive and finite.
  Rate(Clock& clock, Duration period);
  Rate(Clock& clock, double hz);

  // Sleeps until the next boundary; true when reached, false on shutdown.
  bool sleep();
  // Forget the schedule: the next sleep() re-anchors at the clock's current time.
  void reset() { anchored_ = false; }

  Duration period() const { return period_; }
  std::uint64_t overruns() const { return overruns_; }
  // The boundary the next sleep() waits for (invalid before the first sleep).
  TimePoint next_wakeup() const { return anchored_ ? next_ : TimePoint::invalid(clock_.type()); }

 private:
  void anchor(const TimePoint& now);

  Clock& clock_;
  Duration period_;
  bool anchored_ = false;
  TimePoint next_;
  std::uint64_t overruns_ = 0;
};

// The first k * period strictly after t (floor division, also for negative times).
std::int64_t next_boundary_after(std::int64_t t_ns, std::int64_t period_ns);

}  // namespace curvetrack::time
