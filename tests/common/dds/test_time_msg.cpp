#include <gtest/gtest.h>

#include "dds/time_msg.hpp"

using curvetrack::dds::from_time_msg;
using curvetrack::dds::to_time_msg;

TEST(TimeMsg, SplitsIntoSecondsAndNanoseconds)
{
  const auto t = to_time_msg(12'345'678'901);
  EXPECT_EQ(t.sec(), 12);
  EXPECT_EQ(t.nanosec(), 345'678'901u);
  EXPECT_EQ(from_time_msg(t), 12'345'678'901);
}

TEST(TimeMsg, NegativeTimesKeepNanosecInRange)
{
  const auto t = to_time_msg(-1);
  EXPECT_EQ(t.sec(), -1);
  EXPECT_EQ(t.nanosec(), 999'999'999u);
  EXPECT_EQ(from_time_msg(t), -1);
  for (int64_t ns : {int64_t{0}, int64_t{999'999'999}, int64_t{1'000'000'000}, int64_t{-2'500'000'000}})
    EXPECT_EQ(from_time_msg(to_time_msg(ns)), ns);
}
