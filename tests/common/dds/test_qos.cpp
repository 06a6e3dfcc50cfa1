#include <gtest/gtest.h>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/qos.hpp"

using curvetrack::dds::QosPreset;
namespace fdds = eprosima::fastdds::dds;

TEST(QosPreset, SensorIsBestEffortKeepLast5)
{
  const auto w = QosPreset::sensor().writer_qos();
  const auto r = QosPreset::sensor().reader_qos();
  EXPECT_EQ(w.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 5);
  EXPECT_EQ(r.history().depth, 5);
  EXPECT_EQ(QosPreset::sensor().describe(), "best_effort, volatile, keep_last 5");
}

TEST(QosPreset, ReliableTakesItsDepth)
{
  const auto w = QosPreset::reliable(25).writer_qos();
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(w.history().depth, 25);
  EXPECT_EQ(QosPreset::reliable().depth, 10);
}

TEST(QosPreset, LatchedIsReliableTransientLocalKeepLast1)
{
  const auto w = QosPreset::latched().writer_qos();
  const auto r = QosPreset::latched().reader_qos();
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_EQ(QosPreset::latched().describe(), "reliable, transient_local, keep_last 1");
}

TEST(QosPreset, SamplesIsReliableKeepLast1000AndResourceLimitsHoldIt)
{
  const auto w = QosPreset::samples().writer_qos();
  const auto r = QosPreset::samples().reader_qos();
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.history().depth, 1000);
  EXPECT_EQ(r.history().depth, 1000);
  EXPECT_TRUE(w.resource_limits().max_samples <= 0 || w.resource_limits().max_samples >= 1000);
  EXPECT_TRUE(r.resource_limits().max_samples <= 0 || r.resource_limits().max_samples >= 1000);
}

TEST(QosPreset, PolicyNames)
{
  EXPECT_EQ(curvetrack::dds::qos_policy_name(fdds::RELIABILITY_QOS_POLICY_ID), "RELIABILITY");
  EXPECT_EQ(curvetrack::dds::qos_policy_name(fdds::DURABILITY_QOS_POLICY_ID), "DURABILITY");
  EXPECT_EQ(curvetrack::dds::qos_policy_name(9999), "POLICY_9999");
}
