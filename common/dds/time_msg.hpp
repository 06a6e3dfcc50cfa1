// Conversions between int64 nanoseconds and the IDL Time {int32 sec; uint32 nanosec}.
#pragma once

#include <cstdint>

#include "curvetrack_msgs/Time.h"

namespace curvetrack::dds {

inline builtin_interfaces::msg::Time to_time_msg(int64_t ns)
{
  int64_t sec = ns / 1000000000;
  int64_t rem = ns % 1000000000;
  if (rem < 0) {  // floor division: nanosec is always in [0, 1e9)
    rem += 1000000000;
    sec -= 1;
  }
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(sec));
  t.nanosec(static_cast<uint32_t>(rem));
  return t;
}

inline int64_t from_time_msg(const builtin_interfaces::msg::Time& t)
{
  return static_cast<int64_t>(t.sec()) * 1000000000 + static_cast<int64_t>(t.nanosec());
}

}  // namespace curvetrack::dds
