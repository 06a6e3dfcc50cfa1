#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "time/time_point.hpp"

using namespace curvetrack::time;

TEST(TimePoint, DefaultIsInvalidAndArithmeticKeepsClock)
{
  EXPECT_FALSE(TimePoint().is_valid());
  EXPECT_FALSE(TimePoint::invalid(ClockType::Sim).is_valid());
  EXPECT_EQ(TimePoint::invalid(ClockType::Sim).clock_type(), ClockType::Sim);
  const TimePoint t(1'500'000'000, ClockType::Sim);
  EXPECT_TRUE(t.is_valid());
  EXPECT_DOUBLE_EQ(t.seconds(), 1.5);
  const TimePoint later = t + std::chrono::milliseconds(20);
  EXPECT_EQ(later.nanoseconds(), 1'520'000'000);
  EXPECT_EQ(later.clock_type(), ClockType::Sim);
  EXPECT_EQ(later - t, std::chrono::milliseconds(20));
  EXPECT_LT(t, later);
  EXPECT_THROW(t - TimePoint(0, ClockType::Steady), std::invalid_argument);
  EXPECT_THROW(t - TimePoint::invalid(ClockType::Sim), std::invalid_argument);
}

TEST(TimeMsg, ConvertsBothWaysWithFloorForNegatives)
{
  TimeMsg m = to_time_msg(1'500'000'001);
  EXPECT_EQ(m.sec, 1);
  EXPECT_EQ(m.nanosec, 500'000'001u);
  m = to_time_msg(-1);
  EXPECT_EQ(m.sec, -1);
  EXPECT_EQ(m.nanosec, 999'999'999u);
  m = to_time_msg(-2'000'000'000);
  EXPECT_EQ(m.sec, -2);
  EXPECT_EQ(m.nanosec, 0u);
  for (std::int64_t ns : {std::int64_t{0}, std::int64_t{1}, std::int64_t{-1}, std::int64_t{123456789012345},
                          std::int64_t{-987654321987}})
    EXPECT_EQ(from_time_msg(to_time_msg(ns)), ns) << ns;
  EXPECT_THROW(to_time_msg(std::int64_t{1} << 62), std::out_of_range);
  EXPECT_THROW(from_time_msg(TimeMsg{0, 1'000'000'000u}), std::invalid_argument);
  EXPECT_EQ(from_time_msg(TimeMsg{std::numeric_limits<std::int32_t>::max(), 999'999'999u}),
            std::int64_t{std::numeric_limits<std::int32_t>::max()} * 1'000'000'000 + 999'999'999);
}

TEST(TimeMsg, StampProblemNamesWhatMakesAReceivedTimeUnusable)
{
  EXPECT_EQ(stamp_problem(TimeMsg{0, 0}), "");
  EXPECT_EQ(stamp_problem(TimeMsg{std::numeric_limits<std::int32_t>::max(), 999'999'999u}), "");
  EXPECT_EQ(stamp_problem(TimeMsg{5, 2'000'000'000u}), "nanosec 2000000000 is not below 1e9");
  EXPECT_EQ(stamp_problem(TimeMsg{0, 1'000'000'000u}), "nanosec 1000000000 is not below 1e9");
  EXPECT_EQ(stamp_problem(TimeMsg{-1, 0}), "sec -1 is before the epoch");
  // What passes the check converts without throwing.
  EXPECT_NO_THROW(from_time_msg(TimeMsg{0, 999'999'999u}));
}

TEST(Seconds, ConvertsAndRejectsNonRepresentable)
{
  EXPECT_EQ(seconds_to_nanoseconds(0.02), 20'000'000);
  EXPECT_EQ(seconds_to_nanoseconds(-1.5), -1'500'000'000);
  EXPECT_EQ(from_seconds(0.001), std::chrono::milliseconds(1));
  EXPECT_DOUBLE_EQ(to_seconds(std::int64_t{2'500'000'000}), 2.5);
  EXPECT_DOUBLE_EQ(to_seconds(std::chrono::milliseconds(20)), 0.02);
  EXPECT_THROW(seconds_to_nanoseconds(std::nan("")), std::invalid_argument);
  EXPECT_THROW(seconds_to_nanoseconds(INFINITY), std::invalid_argument);
  EXPECT_THROW(seconds_to_nanoseconds(1e10), std::invalid_argument);
}

namespace {
// The accessor shape fastddsgen generates for builtin_interfaces::msg::Time.
class FakeIdlTime {
 public:
  void sec(std::int32_t v) { sec_ = v; }
  std::int32_t sec() const { return sec_; }
  void nanosec(std::uint32_t v) { nanosec_ = v; }
  std::uint32_t nanosec() const { return nanosec_; }

 private:
  std::int32_t sec_ = 0;
  std::uint32_t nanosec_ = 0;
};
}  // namespace

TEST(TimeMsg, IdlAdaptersUseGeneratedAccessors)
{
  FakeIdlTime msg;
  to_idl(3'000'000'007, msg);
  EXPECT_EQ(msg.sec(), 3);
  EXPECT_EQ(msg.nanosec(), 7u);
  EXPECT_EQ(from_idl(msg), 3'000'000'007);
}
