// affine_test.cpp: affine forms cancel correlated terms exactly and stay sound.
#include "range/Affine.h"

#include <gtest/gtest.h>

#include <random>

using fx::ranges::Affine;
using fx::ranges::Interval;

TEST(Affine, XMinusXIsExactlyZero) {
  const Affine x = Affine::fresh(Interval(-1, 1), 1);
  EXPECT_EQ((x - x).range(), Interval(0, 0));
  const Affine y = Affine::fresh(Interval(2, 3), 2);
  const Interval r = ((x + y) - (x - y)).range(); // 2y
  EXPECT_NEAR(r.lo, 4, 1e-14);
  EXPECT_NEAR(r.hi, 6, 1e-14);
}

TEST(Affine, ProductAndReciprocalAreSound) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 2000; ++t) {
    const double lo = 0.1 + std::fabs(u(g)) * 10, w = std::fabs(u(g)) * 10;
    const Affine x = Affine::fresh(Interval(lo, lo + w), 1);
    const Affine y = Affine::fresh(Interval(-1, 2), 2);
    const Affine inv = Affine::reciprocal(x, Interval(lo, lo + w), 3);
    const Affine prod = x * y;
    const double ex = u(g), ey = u(g);
    const long double xv = x.center() + (x.radius()) * ex; // a point of x
    const long double yv = 0.5 + 1.5 * ey;
    if (xv < lo || xv > lo + w)
      continue;
    EXPECT_TRUE(inv.range().contains(static_cast<double>(1.0L / xv)));
    const Interval pr = prod.range();
    EXPECT_TRUE(pr.lo <= xv * yv && xv * yv <= pr.hi);
  }
}

TEST(Affine, TermCapKeepsSoundness) {
  Affine sum = Affine::constant(0);
  for (int i = 1; i <= 200; ++i)
    sum = sum + Affine::fresh(Interval(-1.0 / i, 1.0 / i), i);
  EXPECT_LE(sum.terms(), Affine::kMaxTerms);
  double h = 0;
  for (int i = 1; i <= 200; ++i)
    h += 1.0 / i;
  EXPECT_LE(sum.range().lo, -h + 1e-12);
  EXPECT_GE(sum.range().hi, h - 1e-12);
}
