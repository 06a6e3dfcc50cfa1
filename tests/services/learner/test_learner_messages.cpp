// learner_messages: a learning/samples message becomes the FlightSample the logic works on, field
// for field, and back.
#include <gtest/gtest.h>

#include <stdexcept>

#include "learner/learner_messages.hpp"
#include "time/time_point.hpp"

namespace {

using curvetrack::learner::FlightSample;
namespace msg = curvetrack_msgs::msg;

msg::IrlSample sample_message()
{
  msg::IrlSample m;
  curvetrack::time::to_idl(12'345'678'901, m.header().stamp());
  m.policy_version(7);
  m.episode(3);
  m.e_start({1.5, -2.5, 0.25});
  m.e_end({1.0, -2.0, 0.125});
  m.rho(42.5);
  m.interval(0.1);
  return m;
}

TEST(LearnerMessages, ASampleMessageBecomesAFlightSampleFieldForField)
{
  const FlightSample s = curvetrack::learner::from_msg(sample_message());
  EXPECT_EQ(s.irl.policy_version, 7u);
  EXPECT_EQ(s.episode, 3u);
  EXPECT_EQ(s.end_ns, 12'345'678'901);
  EXPECT_DOUBLE_EQ(s.end_seconds(), 12.345678901);
  EXPECT_DOUBLE_EQ(s.start_seconds(), 12.245678901);
  EXPECT_EQ(s.irl.e_start, Eigen::Vector3d(1.5, -2.5, 0.25));
  EXPECT_EQ(s.irl.e_end, Eigen::Vector3d(1.0, -2.0, 0.125));
  EXPECT_EQ(s.irl.rho, 42.5);
  EXPECT_EQ(s.irl.interval, 0.1);
}

TEST(LearnerMessages, ToMsgIsTheInverse)
{
  const msg::IrlSample m = sample_message();
  const msg::IrlSample back = curvetrack::learner::to_msg(curvetrack::learner::from_msg(m));
  EXPECT_EQ(back, m);
}

TEST(LearnerMessages, AnInvalidStampIsRefusedNotConverted)
{
  msg::IrlSample m = sample_message();
  m.header().stamp().nanosec(2'000'000'000);
  EXPECT_THROW(curvetrack::learner::from_msg(m), std::invalid_argument);
}

}  // namespace
