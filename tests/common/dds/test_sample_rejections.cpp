// The per-topic count of refused samples (no DDS entity needed).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "dds/sample_rejections.hpp"

using curvetrack::dds::SampleRejections;

TEST(SampleRejections, CountsPerTopicAndInTotal)
{
  SampleRejections r;
  EXPECT_EQ(r.total(), 0u);
  EXPECT_EQ(r.count("/uav1/state"), 0u);
  r.reject("/uav1/state", "header.stamp", "nanosec 2000000000 is not below 1e9");
  r.reject("/uav1/state", "x, y or psi", "not finite");
  r.reject("/clock", "clock", "sec -1 is before the epoch");
  EXPECT_EQ(r.count("/uav1/state"), 2u);
  EXPECT_EQ(r.count("/clock"), 1u);
  EXPECT_EQ(r.total(), 3u);
  const auto by_topic = r.by_topic();
  ASSERT_EQ(by_topic.size(), 2u);
  EXPECT_EQ(by_topic.at("/uav1/state"), 2u);
}

TEST(SampleRejections, CountsFromManyThreadsWithoutLosingOne)
{
  SampleRejections r;
  std::vector<std::thread> threads;
  threads.reserve(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&r, t] {
      for (int i = 0; i < 1000; ++i) r.reject("/topic" + std::to_string(t % 2), "field", "why");
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(r.total(), 4000u);
  EXPECT_EQ(r.count("/topic0"), 2000u);
}
