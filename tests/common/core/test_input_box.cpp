#include <gtest/gtest.h>

#include "core/input_box.hpp"

using curvetrack::InputBox;

TEST(InputBox, DefaultsAreTable1AndValid)
{
  InputBox box;
  EXPECT_EQ(box.validation_error(), "");
  EXPECT_DOUBLE_EQ(box.u_min(0), 14.0);
  EXPECT_DOUBLE_EQ(box.u_max(0), 24.0);
  EXPECT_DOUBLE_EQ(box.u_min(1), -0.6);
  EXPECT_DOUBLE_EQ(box.u_max(1), 0.6);
  EXPECT_TRUE(box.contains(19.0, 0.0));
  EXPECT_FALSE(box.contains(13.9, 0.0));
  EXPECT_FALSE(box.contains(19.0, -0.61));
}

TEST(InputBox, RejectsInvertedOrNonFiniteBounds)
{
  EXPECT_NE((InputBox{18.0, 10.0, 0.6}).validation_error(), "");
  EXPECT_NE((InputBox{10.0, 18.0, 0.0}).validation_error(), "");
  EXPECT_NE((InputBox{10.0, NAN, 0.6}).validation_error(), "");
  EXPECT_NE((InputBox{-1.0, 18.0, 0.6}).validation_error(), "");
}
