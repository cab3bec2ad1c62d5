// scale_test.cpp: price selection at the boundaries of the word.
#include "scale/Scale.h"

#include <gtest/gtest.h>

#include <cmath>

using fx::scale::Price;
using fx::scale::pow2_price;

TEST(Price, FinestPowerOfTwoThatFits) {
  EXPECT_EQ(pow2_price(0.24, 32).exp, -33);  // 0.24 / 2^-33 = 2.06e9
  EXPECT_EQ(pow2_price(1.0, 32).exp, -30);   // 1.0 needs Q1.30
  EXPECT_EQ(pow2_price(0.999, 32).exp, -31); // Q0.31
  EXPECT_EQ(pow2_price(1000.0, 32).exp, -21);
  EXPECT_EQ(pow2_price(3e9, 32).exp, 1);
  EXPECT_EQ(pow2_price(1.0, 16).exp, -14);
  // The chosen price always fits with half an LSB of rounding, one finer never does.
  for (double m = 1e-12; m < 1e12; m *= 1.37) {
    const Price p = pow2_price(m, 32);
    EXPECT_LE(m / p.price + 0.5, 2147483647.0) << m;
    EXPECT_GT(m / (p.price / 2) + 0.5, 2147483647.0) << m;
  }
}

TEST(Price, ZeroAndUnbounded) {
  EXPECT_TRUE(pow2_price(0.0, 32).zero);
  EXPECT_TRUE(pow2_price(INFINITY, 32).unbounded);
}

TEST(Price, DictatedPricesAreKeptAndChecked) {
  const Price p = fx::scale::dictated_price(0.05 / 206264.8, 1e-3, 32);
  EXPECT_TRUE(p.dictated);
  EXPECT_FALSE(p.pow2);
  EXPECT_NEAR(p.raw_max, 1e-3 / (0.05 / 206264.8), 1e-6);
  EXPECT_EQ(fx::scale::q_format(pow2_price(0.24, 32), 32), "Q-2.33");
  EXPECT_EQ(fx::scale::price_str(pow2_price(1.0, 32)), "2^-30");
}
