// interval_test.cpp: the interval domain is sound (random points of the operands give
// results inside the result interval, checked in long double) and exact where the double
// result is exact.
#include "range/Interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using fx::ranges::Interval;

namespace {

Interval random_interval(std::mt19937_64 &g, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  double a = u(g), b = u(g);
  if (a > b) std::swap(a, b);
  return {a, b};
}

double pick(std::mt19937_64 &g, const Interval &i) {
  std::uniform_real_distribution<double> u(0, 1);
  const double t = u(g);
  return t < 0.05 ? i.lo : t > 0.95 ? i.hi : i.lo + (i.hi - i.lo) * u(g);
}

TEST(Interval, ArithmeticIsSoundAgainstLongDouble) {
  std::mt19937_64 g(7);
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::ldexp(1.0, static_cast<int>(g() % 40) - 20);
    const Interval a = random_interval(g, scale), b = random_interval(g, scale);
    const long double x = pick(g, a), y = pick(g, b);
    const Interval s = a + b, d = a - b, p = a * b;
    EXPECT_TRUE(s.lo <= x + y && x + y <= s.hi);
    EXPECT_TRUE(d.lo <= x - y && x - y <= d.hi);
    EXPECT_TRUE(p.lo <= x * y && x * y <= p.hi) << a.str() << " * " << b.str();
    if (!b.contains_zero()) {
      const Interval q = a / b;
      EXPECT_TRUE(q.lo <= x / y && x / y <= q.hi) << a.str() << " / " << b.str();
    }
    const Interval sq = sqrt(Interval(std::fabs(a.lo) < std::fabs(a.hi) ? 0 : 0, std::fabs(a.hi)));
    const long double r = std::fabs(static_cast<double>(x));
    if (r <= std::fabs(a.hi)) {
      EXPECT_TRUE(sq.lo <= sqrtl(r) && sqrtl(r) <= sq.hi);
    }
    const Interval sn = sin(a), cs = cos(a);
    EXPECT_TRUE(sn.lo <= sinl(x) + 1e-15 && sinl(x) - 1e-15 <= sn.hi);
    EXPECT_TRUE(cs.lo <= cosl(x) + 1e-15 && cosl(x) - 1e-15 <= cs.hi);
  }
}

TEST(Interval, ExactResultsAreNotWidened) {
  EXPECT_EQ((Interval(1, 1) / Interval(1, 1)), Interval(1, 1));
  EXPECT_EQ((Interval(0.5, 0.5) + Interval(0.25, 0.25)), Interval(0.75, 0.75));
  EXPECT_EQ((Interval(-2, 3) * Interval(4, 4)), Interval(-8, 12));
  EXPECT_EQ(sqrt(Interval(4, 9)), Interval(2, 3));
  // 0.1 + 0.2 is inexact in double: the interval must straddle the exact sum.
  const Interval s = Interval::point(0.1) + Interval::point(0.2);
  EXPECT_LT(s.lo, s.hi);
}

TEST(Interval, SineFindsItsExtremesInside) {
  const Interval s = sin(Interval(0, M_PI));
  EXPECT_DOUBLE_EQ(s.hi, 1.0);
  EXPECT_LE(s.lo, 0.0);
  const Interval c = cos(Interval(3, 3.3)); // contains pi: cos reaches -1
  EXPECT_DOUBLE_EQ(c.lo, -1.0);
  EXPECT_EQ(sin(Interval(-10, 10)), Interval(-1, 1));
}

TEST(Interval, DivisionByARangeContainingZeroIsUnbounded) {
  EXPECT_FALSE((Interval(1, 2) / Interval(-1, 1)).bounded());
  EXPECT_TRUE((Interval(1, 2) / Interval(0.5, 1)).bounded());
}

} // namespace
