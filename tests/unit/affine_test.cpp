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

// a / b of forms sharing symbols: the linear-fractional range, certified, not the quotient
// of the two ranges (z / (z + 1) over z in [0, 999]: [0, 0.999], not [0, 999]).
TEST(Affine, QuotientOfCorrelatedFormsIsTight) {
  const Affine z = Affine::fresh(Interval(0, 999), 1);
  const Interval q = Affine::quotient_range(z, z + Affine::constant(1.0));
  EXPECT_LE(q.lo, 0.0);
  EXPECT_GE(q.lo, -1e-9);
  EXPECT_GE(q.hi, 0.999);
  EXPECT_LE(q.hi, 0.999 + 1e-9);
  // independent forms: the quotient of the ranges is exact already (no tightening offered)
  const Affine y = Affine::fresh(Interval(1, 2), 2);
  EXPECT_FALSE(Affine::quotient_range(z, y).bounded());
  // a denominator that can be 0: none
  EXPECT_FALSE(Affine::quotient_range(y, z - Affine::constant(1.0)).bounded());
}

// Random forms over three shared variables and one in the numerator only: every value the
// pair takes at once (the same variables on both sides) lies in the range, and the range's
// ends are reached at the box's vertices within a relative 1e-9.
TEST(Affine, QuotientRangeIsSoundAndReached) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int tightened = 0;
  for (int t = 0; t < 300; ++t) {
    double lo[4], hi[4], ca[4], cb[4];
    const double ca0 = u(g), cb0 = 20.0 + 10 * u(g);
    Affine a = Affine::constant(ca0), b = Affine::constant(cb0);
    for (int i = 0; i < 4; ++i) {
      lo[i] = u(g) * 5;
      hi[i] = lo[i] + 0.1 + std::fabs(u(g)) * 5;
      ca[i] = u(g);
      cb[i] = i == 3 ? 0.0 : u(g) * 0.3;
      const Affine x = Affine::fresh(Interval(lo[i], hi[i]), i + 1);
      a = a + x.scaled(ca[i]);
      b = b + x.scaled(cb[i]);
    }
    const Interval q = Affine::quotient_range(a, b);
    ASSERT_TRUE(q.bounded());
    ++tightened;
    auto value = [&](const double *x) {
      long double na = ca0, nb = cb0;
      for (int i = 0; i < 4; ++i) {
        na += static_cast<long double>(ca[i]) * x[i];
        nb += static_cast<long double>(cb[i]) * x[i];
      }
      return na / nb;
    };
    long double vlo = INFINITY, vhi = -INFINITY;
    for (int v = 0; v < 16; ++v) { // the box's vertices
      double x[4];
      for (int i = 0; i < 4; ++i)
        x[i] = (v >> i) & 1 ? hi[i] : lo[i];
      vlo = std::min(vlo, value(x));
      vhi = std::max(vhi, value(x));
    }
    for (int k = 0; k < 50; ++k) { // inside points
      double x[4];
      for (int i = 0; i < 4; ++i)
        x[i] = lo[i] + (hi[i] - lo[i]) * (0.5 + 0.5 * u(g));
      const long double v = value(x);
      EXPECT_TRUE(q.lo <= v && v <= q.hi) << t;
    }
    EXPECT_LE(q.lo, vlo);
    EXPECT_GE(q.hi, vhi);
    EXPECT_NEAR(static_cast<double>(q.lo), static_cast<double>(vlo), 1e-9 * (1 + std::fabs(static_cast<double>(vlo))));
    EXPECT_NEAR(static_cast<double>(q.hi), static_cast<double>(vhi), 1e-9 * (1 + std::fabs(static_cast<double>(vhi))));
  }
  EXPECT_EQ(tightened, 300);
}
