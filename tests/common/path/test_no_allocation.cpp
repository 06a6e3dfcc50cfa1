// at() and nearest() run in the control loop and in training loops: they must not allocate.
// The binary counts allocations with tests/support/allocation_counter.hpp.
#include <gtest/gtest.h>

#include "path/path.hpp"
#include "path/vtp.hpp"
#include "path_fixtures.hpp"
#include "support/allocation_counter.hpp"

using curvetrack::test::g_allocations;

TEST(PathHotPath, AtNearestAndVtpDoNotAllocate)
{
  using namespace curvetrack::path;
  const Path path(curvetrack::path::testing::wiggly_points(), true);
  const VirtualTargetPoint vtp(path, 19.0);
  double sum = 0.0;
  const long before = g_allocations.load();
  double hint = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double s = 0.77 * k;
    const PathPoint p = path.at(s);
    sum += p.kappa + path.at_parameter(0.01 * k).x + vtp.at(0.05 * k).point.psi;
    hint = path.nearest(p.x + 3.0, p.y - 2.0, hint, 40.0);
    sum += hint;
  }
  sum += path.nearest(1000.0, 1000.0);  // global search too
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  // The counter itself works: sample() returns a vector.
  const long before_sample = g_allocations.load();
  const auto points = path.sample(10.0);
  EXPECT_GT(g_allocations.load() - before_sample, 0);
  EXPECT_FALSE(points.empty());
}
