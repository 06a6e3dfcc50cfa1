#include "time/time_point.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace curvetrack::time {

namespace {
constexpr std::int64_t kNsPerSec = 1'000'000'000;
}

const char* clock_type_name(ClockType type)
{
  switch (type) {
    case ClockType::Steady: return "steady";
    case ClockType::System: return "system";
    case ClockType::Sim: return "sim";
  }
  return "?";
}

Duration TimePoint::operator-(const TimePoint& other) const
{
  if (!valid_ || !other.valid_) throw std::invalid_argument("time difference with an invalid (not started) time point");
  if (type_ != other.type_)
    throw std::invalid_argument(std::string("time difference across clocks: ") + clock_type_name(type_) + " - " +
                                clock_type_name(other.type_));
  return Duration(ns_ - other.ns_);
}

TimeMsg to_time_msg(std::int64_t nanoseconds)
{
  std::int64_t sec = nanoseconds / kNsPerSec;
  std::int64_t rem = nanoseconds % kNsPerSec;
  if (rem < 0) {  // floor, so nanosec stays in [0, 1e9)
    rem += kNsPerSec;
    sec -= 1;
  }
  if (sec < std::numeric_limits<std::int32_t>::min() || sec > std::numeric_limits<std::int32_t>::max())
    throw std::out_of_range("time " + std::to_string(nanoseconds) + " ns does not fit Time{int32 sec}");
  return TimeMsg{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rem)};
}

std::int64_t from_time_msg(const TimeMsg& msg)
{
  if (msg.nanosec >= kNsPerSec)
    throw std::invalid_argument("Time.nanosec " + std::to_string(msg.nanosec) + " is not below 1e9");
  return static_cast<std::int64_t>(msg.sec) * kNsPerSec + msg.nanosec;
}

std::string stamp_problem(const TimeMsg& msg)
{
  if (msg.nanosec >= kNsPerSec) return "nanosec " + std::to_string(msg.nanosec) + " is not below 1e9";
  if (msg.sec < 0) return "sec " + std::to_string(msg.sec) + " is before the epoch";
  return {};
}

std::int64_t seconds_to_nanoseconds(double seconds)
{
  const double ns = std::round(seconds * 1e9);
  // 9.2e18 ns is ~292 years: beyond it int64 overflows.
  if (!std::isfinite(ns) || std::fabs(ns) >= 9.2e18)
    throw std::invalid_argument("time " + std::to_string(seconds) + " s is not representable in int64 nanoseconds");
  return static_cast<std::int64_t>(ns);
}

}  // namespace curvetrack::time
