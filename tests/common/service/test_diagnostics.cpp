// Diagnostics counters include the node's refused samples, in total and per topic.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>

#include "service/diagnostics.hpp"
#include "support/process.hpp"

namespace {

std::map<std::string, int64_t> counters(const curvetrack_msgs::msg::Diagnostics& d)
{
  std::map<std::string, int64_t> out;
  for (const auto& c : d.counters()) out[c.name()] = c.value();
  return out;
}

}  // namespace

TEST(Diagnostics, RejectedSamplesArePublishedInTotalAndPerTopic)
{
  curvetrack::dds::NodeOptions o;
  o.name = "diag";
  o.ns = "/uav3";
  o.domain_id = curvetrack::test::test_domain_id();
  curvetrack::dds::Node node(o);
  curvetrack::service::Diagnostics diagnostics(node, "test", std::chrono::milliseconds(0));
  diagnostics.counter("stale_state") = 2;
  auto c = counters(diagnostics.snapshot());
  EXPECT_EQ(c.at("rejected_samples"), 0);  // always there, so a tool can rely on it
  EXPECT_EQ(c.at("stale_state"), 2);
  node.reject_sample("state", "header.stamp", "nanosec 2000000000 is not below 1e9");
  node.reject_sample("state", "header.stamp", "nanosec 2000000000 is not below 1e9");
  node.reject_sample("/clock", "clock", "sec -1 is before the epoch");
  c = counters(diagnostics.snapshot());
  EXPECT_EQ(c.at("rejected_samples"), 3);
  EXPECT_EQ(c.at("rejected_samples:/uav3/state"), 2);
  EXPECT_EQ(c.at("rejected_samples:/clock"), 1);
}
