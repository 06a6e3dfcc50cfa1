#include <gtest/gtest.h>

#include <cmath>

#include "learning/irl_sample.hpp"

namespace curvetrack::learning {
namespace {

IrlSample sample(std::uint32_t version, double rho = 1.0)
{
  IrlSample s;
  s.policy_version = version;
  s.rho = rho;
  s.interval = 0.1;
  s.e_end = Eigen::Vector3d(1, 2, 3);
  return s;
}

TEST(BatchAssembler, KeepsOnlyTheCurrentVersionAndDropsTheRest)
{
  BatchAssembler b(3);
  b.set_version(2);
  EXPECT_FALSE(b.add(sample(1)));
  EXPECT_TRUE(b.add(sample(2)));
  EXPECT_TRUE(b.add(sample(2)));
  EXPECT_FALSE(b.ready());
  EXPECT_FALSE(b.add(sample(3)));
  EXPECT_FALSE(b.add(sample(2, NAN)));  // not finite: dropped too
  EXPECT_TRUE(b.add(sample(2)));
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.dropped(), 3u);
  const auto batch = b.take();
  EXPECT_EQ(batch.size(), 3u);
  for (const auto& s : batch) EXPECT_EQ(s.policy_version, 2u);
  EXPECT_EQ(b.size(), 0u);
}

TEST(BatchAssembler, ANewVersionDiscardsHeldSamples)
{
  BatchAssembler b(10);
  b.add(sample(0));
  b.add(sample(0));
  b.set_version(1);
  EXPECT_EQ(b.size(), 0u);
  EXPECT_EQ(b.dropped(), 2u);
  EXPECT_THROW(BatchAssembler(0), std::invalid_argument);
}

TEST(SamplesOfVersion, FiltersAStream)
{
  std::size_t dropped = 0;
  const auto kept = samples_of_version({sample(0), sample(1), sample(1), sample(2)}, 1, &dropped);
  EXPECT_EQ(kept.size(), 2u);
  EXPECT_EQ(dropped, 2u);
}

}  // namespace
}  // namespace curvetrack::learning
