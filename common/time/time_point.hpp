// Time points of one of three clocks, durations, and the IDL Time shape {int32 sec; uint32 nanosec}.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace curvetrack::time {

using Duration = std::chrono::nanoseconds;

enum class ClockType {
  Steady,  // monotonic wall time since an arbitrary epoch: control loops, timeouts
  System,  // wall time since the Unix epoch: stamps comparable across hosts
  Sim,     // time from /clock (use_sim_time): advances only when the sim says so
};

const char* clock_type_name(ClockType type);

class TimePoint {
 public:
  // Not a time: what a sim clock reports before its first /clock message.
  constexpr TimePoint() = default;
  constexpr TimePoint(std::int64_t nanoseconds, ClockType type) : ns_(nanoseconds), type_(type), valid_(true) {}
  static constexpr TimePoint invalid(ClockType type)
  {
    TimePoint t;
    t.type_ = type;
    return t;
  }

  constexpr bool is_valid() const { return valid_; }
  constexpr std::int64_t nanoseconds() const { return ns_; }
  constexpr ClockType clock_type() const { return type_; }
  double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr TimePoint operator+(Duration d) const { return {ns_ + d.count(), type_, valid_}; }
  constexpr TimePoint operator-(Duration d) const { return {ns_ - d.count(), type_, valid_}; }
  // Throws std::invalid_argument for points of different clocks or an invalid point.
  Duration operator-(const TimePoint& other) const;

  // Ordering by nanoseconds; comparing points of different clocks is meaningless (not checked).
  constexpr bool operator<(const TimePoint& o) const { return ns_ < o.ns_; }
  constexpr bool operator<=(const TimePoint& o) const { return ns_ <= o.ns_; }
  constexpr bool operator>(const TimePoint& o) const { return ns_ > o.ns_; }
  constexpr bool operator>=(const TimePoint& o) const { return ns_ >= o.ns_; }
  constexpr bool operator==(const TimePoint& o) const { return ns_ == o.ns_ && type_ == o.type_ && valid_ == o.valid_; }
  constexpr bool operator!=(const TimePoint& o) const { return !(*this == o); }

 private:
  constexpr TimePoint(std::int64_t ns, ClockType type, bool valid) : ns_(ns), type_(type), valid_(valid) {}
  std::int64_t ns_ = 0;
  ClockType type_ = ClockType::Steady;
  bool valid_ = false;
};

// builtin_interfaces::msg::Time: nanosec in [0, 1e9), negative times have negative sec (as ROS 2).
struct TimeMsg {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};

// Throws std::out_of_range when sec does not fit int32 (year 2038 for system time).
TimeMsg to_time_msg(std::int64_t nanoseconds);
// Throws std::invalid_argument when nanosec >= 1e9.
std::int64_t from_time_msg(const TimeMsg& msg);
// Why a received time cannot be used as a stamp, or "" when it can: nanosec must be below 1e9 and
// the time not before the epoch (sec >= 0; every clock of the system, sim time included, starts at
// or after it). Check samples from the wire with it before from_time_msg/from_idl.
std::string stamp_problem(const TimeMsg& msg);

constexpr double to_seconds(std::int64_t nanoseconds) { return static_cast<double>(nanoseconds) * 1e-9; }
inline double to_seconds(Duration d) { return to_seconds(d.count()); }
// Rounded to the nearest nanosecond; throws std::invalid_argument for NaN, inf or overflow.
std::int64_t seconds_to_nanoseconds(double seconds);
inline Duration from_seconds(double seconds) { return Duration(seconds_to_nanoseconds(seconds)); }

// For the generated IDL types (fastddsgen accessors sec()/nanosec()):
//   time::to_idl(t.nanoseconds(), msg.header().stamp());   int64_t ns = time::from_idl(msg.header().stamp());
template <class IdlTime>
void to_idl(std::int64_t nanoseconds, IdlTime& out)
{
  const TimeMsg m = to_time_msg(nanoseconds);
  out.sec(m.sec);
  out.nanosec(m.nanosec);
}

template <class IdlTime>
std::int64_t from_idl(const IdlTime& in)
{
  return from_time_msg(TimeMsg{in.sec(), in.nanosec()});
}

template <class IdlTime>
std::string idl_stamp_problem(const IdlTime& in)
{
  return stamp_problem(TimeMsg{in.sec(), in.nanosec()});
}

}  // namespace curvetrack::time
