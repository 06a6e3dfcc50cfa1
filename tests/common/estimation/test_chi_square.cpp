#include <gtest/gtest.h>

#include "estimation/chi_square.hpp"

using namespace curvetrack::estimation;

TEST(ChiSquare, QuantilesMatchTables)
{
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.8415, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.95, 2), 5.9915, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.999, 2), 13.8155, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 7), 1.6899, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.975, 7), 16.0128, 1e-4);
  EXPECT_NEAR(chi_square_cdf(chi_square_quantile(0.3, 5), 5), 0.3, 1e-10);
}

TEST(ChiSquare, BadArgumentsThrow)
{
  EXPECT_THROW(chi_square_quantile(1.0, 2), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile(0.5, 0), std::invalid_argument);
}
