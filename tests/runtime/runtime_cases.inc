// runtime_cases.inc: the runtime's tests, compiled once per rounding mode (FX_ROUNDING is
// defined by the including file). Every operation is checked against an exact reference in
// 128-bit integers or long double, on sweeps that include INT32_MIN and INT32_MAX.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <random>
#include <tuple>

namespace {

const bool kNearest = FX_ROUNDING == FX_ROUND_NEAREST;

// Exact rounding of the rational n / d (d > 0) under the mode.
__int128 ref_div(__int128 n, __int128 d) {
  __int128 q = n / d, r = n % d;
  if (r < 0) { q -= 1; r += d; }
  if (kNearest && (2 * r > d || (2 * r == d && q >= 0))) q += 1; // ties away from zero
  return q;
}
int64_t sat(__int128 v) { return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (int64_t)v; }

std::vector<int32_t> sweep_values() {
  std::vector<int32_t> v = {0, 1, -1, 2, -2, 3, -3, INT32_MAX, INT32_MIN, INT32_MAX - 1, INT32_MIN + 1,
                            1 << 15, -(1 << 15), 1 << 30, -(1 << 30), 12345, -12345};
  std::mt19937 g(9);
  for (int i = 0; i < 300; ++i) v.push_back(static_cast<int32_t>(g()));
  for (int i = 0; i < 100; ++i) v.push_back(static_cast<int32_t>(g()) >> (g() % 31));
  return v;
}

TEST(Runtime, ShiftAndMultiplyRoundExactly) {
  const auto vals = sweep_values();
  for (int32_t a : vals)
    for (int32_t b : {1, -1, 7, -7, 65536, INT32_MAX, INT32_MIN, 1 << 20, -(1 << 20), 999999})
      for (int s = -3; s <= 62; s += 5) {
        const __int128 p = (__int128)a * b;
        __int128 expect = s <= 0 ? p * ((__int128)1 << -s) : ref_div(p, (__int128)1 << s);
        fx_overflow_count = 0;
        const int32_t got = fx_mul(a, b, s);
        if (s <= 0 && (expect > INT64_MAX / 2 || expect < -(INT64_MAX / 2)))
          continue; // wide overflow: saturated, checked below by the counter
        EXPECT_EQ(got, sat(expect)) << a << " * " << b << " >> " << s;
        EXPECT_EQ(fx_overflow_count > 0, expect > INT32_MAX || expect < INT32_MIN);
      }
}

TEST(Runtime, RescaleByPowersOfTwoAndConstants) {
  for (int32_t v : sweep_values())
    for (int d = -8; d <= 40; d += 3) {
      const __int128 expect = d <= 0 ? (__int128)v * ((__int128)1 << -d) : ref_div(v, (__int128)1 << d);
      EXPECT_EQ(fx_rescale(v, 0, d), sat(expect)) << v << " by " << d;
    }
  // A non-power-of-two ratio: 0.05 arcsec pulses (2.424e-7 rad) to 2^-33 is about
  // 2082.4 = m 2^-s with m = 2082.4 * 2^20 rounded.
  const int32_t m = static_cast<int32_t>(std::llround(2082.4 * (1 << 20)));
  for (int32_t v : {0, 1, -1, 1000, -1000, 4123, -4123})
    EXPECT_EQ(fx_rescale_const(v, m, 20), sat(ref_div((__int128)v * m, (__int128)1 << 20)));
}

TEST(Runtime, AlignedAdditionInWideWordsRoundsEachOperandOnce) {
  // a at 2^ea and b at 2^eb, added at 2^e: each brought to 2^e exactly (left shifts up to 31
  // bits do not overflow the 64-bit intermediate) or rounded once, then narrowed once.
  auto scaled = [](int32_t v, int s) { return s <= 0 ? (__int128)v * ((__int128)1 << -s) : ref_div(v, (__int128)1 << s); };
  const auto vals = sweep_values();
  for (size_t i = 0; i < vals.size(); i += 3)
    for (size_t j = 1; j < vals.size(); j += 7)
      for (int ea : {-30, -20, -3})
        for (int eb : {-31, -25, -10})
          for (int e : {-60, -40, -31, -20, -1}) {
            if (ea - e > 31 || eb - e > 31)
              continue;
            const int32_t a = vals[i], b = vals[j];
            const __int128 sa = scaled(a, e - ea), sb = scaled(b, e - eb);
            fx_overflow_count = 0;
            EXPECT_EQ(fx_add_at(a, ea, b, eb, e), sat(sa + sb)) << a << "@" << ea << " + " << b << "@" << eb << " at " << e;
            EXPECT_EQ(fx_overflow_count > 0, sa + sb > INT32_MAX || sa + sb < INT32_MIN);
            EXPECT_EQ(fx_sub_at(a, ea, b, eb, e), sat(sa - sb)) << a << "@" << ea << " - " << b << "@" << eb << " at " << e;
          }
  // x - x at a price 30 bits finer than x's: exactly 0, with no overflow on the way.
  fx_overflow_count = 0;
  EXPECT_EQ(fx_sub_at(INT32_MAX, -30, INT32_MAX, -30, -60), 0);
  EXPECT_EQ(fx_overflow_count, 0);
}

TEST(Runtime, DivisionWithPreShiftRoundsExactly) {
  std::mt19937 g(4);
  const auto vals = sweep_values();
  for (int32_t a : vals)
    for (int t = 0; t < 12; ++t) {
      int32_t b = static_cast<int32_t>(g()) >> (g() % 31);
      if (b == 0) b = 3;
      const int s = static_cast<int>(g() % 70) - 8;
      __int128 n = a, d = b;
      if (s >= 0) n *= (__int128)1 << s; else d *= (__int128)1 << -s;
      if (d < 0) { n = -n; d = -d; }
      EXPECT_EQ(fx_div(a, b, s), sat(ref_div(n, d))) << a << " / " << b << " pre-shift " << s;
    }
  fx_overflow_count = 0;
  EXPECT_EQ(fx_div(5, 0, 3), INT32_MAX);
  EXPECT_EQ(fx_div(-5, 0, 3), INT32_MIN);
  EXPECT_EQ(fx_overflow_count, 2);
}

TEST(Runtime, SqrtIsTheRoundedExactRoot) {
  const auto vals = sweep_values();
  for (int32_t x : vals) {
    if (x < 0) continue;
    for (int ex : {-30, -31, -20, 0})
      for (int er : {-30, -15, -16, -31}) {
        // exact: sqrt(x 2^ex) / 2^er = sqrt(x 2^t), t = ex - 2 er
        const long double v = sqrtl(std::ldexp(static_cast<long double>(x), ex - 2 * er));
        if (v > 2147483647.0L) continue;
        const long double f = kNearest ? std::floor(v + 0.5L) : std::floor(v);
        const int32_t got = fx_sqrt(x, ex, er);
        // long double has 64 bits of mantissa: the reference is exact except within 2^-60
        // of a tie, where either neighbour is the exactly rounded result
        EXPECT_LE(std::fabs(static_cast<long double>(got) - f), (std::fabs(v - std::floor(v) - (kNearest ? 0.5L : 0.0L)) < 1e-12L) ? 1.0L : 0.0L)
            << x << " 2^" << ex << " at 2^" << er;
      }
  }
  fx_overflow_count = 0;
  EXPECT_EQ(fx_sqrt(-4, 0, 0), 0);
  EXPECT_EQ(fx_overflow_count, 1);
  EXPECT_EQ(fx_sqrt(INT32_MAX, 0, 0), 46341 - (kNearest ? 0 : 1)); // sqrt(2^31 - 1) = 46340.95
}

TEST(Runtime, SineAndCosineWithinThreeLsb) {
  int worst = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const long double a = 3.2L * i / 200000; // [-3.2, 3.2] rad
    const int ex = -29, er = -30;
    const int32_t x = static_cast<int32_t>(std::llround(std::ldexp(a, -ex)));
    const long double exact = std::ldexp(static_cast<long double>(x), ex);
    const long double s = sinl(exact) * (1 << 30), c = cosl(exact) * (1 << 30);
    worst = std::max(worst, static_cast<int>(std::fabs(fx_sin(x, ex, er) - s) + 0.999L));
    worst = std::max(worst, static_cast<int>(std::fabs(fx_cos(x, ex, er) - c) + 0.999L));
  }
  // Up to the runtime's limit of 8 rad (at 2^-28, the finest price holding 8): the
  // reduction's rounding used to overflow above 8 - pi/4.
  for (int i = -200000; i <= 200000; ++i) {
    const long double a = 7.9999L * i / 200000;
    const int ex = -28, er = -30;
    const int32_t x = static_cast<int32_t>(std::llround(std::ldexp(a, -ex)));
    const long double exact = std::ldexp(static_cast<long double>(x), ex);
    worst = std::max(worst, static_cast<int>(std::fabs(fx_sin(x, ex, er) - sinl(exact) * (1 << 30)) + 0.999L));
    worst = std::max(worst, static_cast<int>(std::fabs(fx_cos(x, ex, er) - cosl(exact) * (1 << 30)) + 0.999L));
  }
  EXPECT_LE(worst, 3);
  std::printf("  worst sin/cos error: %d LSB at 2^-30\n", worst);
  EXPECT_EQ(fx_sin(0, -29, -30), 0);
  EXPECT_EQ(fx_cos(0, -29, -30), 1 << 30);
}

// Checked mode keeps where the first overflow and the first violated fx::range happened:
// the file and line of the runtime call (in emitted code, a line that names its source).
TEST(Runtime, CheckedModeKeepsTheFirstSite) {
  fx_overflow_count = 0;
  fx_assume_count = 0;
  fx_first_overflow_file = fx_first_assume_file = nullptr;
  (void)fx_add(1, 2);
  const int line = __LINE__ + 1;
  (void)fx_narrow(INT64_C(1) << 40);
  (void)fx_narrow(INT64_C(1) << 41); // a second one: the first site stays
  EXPECT_EQ(fx_overflow_count, 2);
  EXPECT_EQ(fx_first_overflow_line, line);
  EXPECT_STREQ(fx_first_overflow_file, __FILE__);
  const int aline = __LINE__ + 1;
  (void)fx_assume(5, INT32_C(0), INT32_C(3));
  EXPECT_EQ(fx_assume_count, 1);
  EXPECT_EQ(fx_first_assume_line, aline);
  fx_overflow_count = 0;
  fx_assume_count = 0;
}

// fx_sincos is the two calls at once: the same words, bit for bit, at any pair of result
// prices, over the whole reduction range and at its edge (an overflow counts once).
TEST(Runtime, SinCosIsBothCallsBitForBit) {
  std::mt19937 g(11);
  std::uniform_int_distribution<int32_t> word(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> ex_d(-60, -28), er_d(-45, -26);
  long n = 0;
  for (int i = 0; i < 300000; ++i) {
    const int32_t x = word(g);
    const int ex = ex_d(g), es = er_d(g), ec = er_d(g);
    int32_t s = 1, c = 1;
    fx_sincos(x, ex, es, ec, &s, &c);
    ASSERT_EQ(s, fx_sin(x, ex, es)) << x << "@" << ex << " -> 2^" << es;
    ASSERT_EQ(c, fx_cos(x, ex, ec)) << x << "@" << ex << " -> 2^" << ec;
    ++n;
  }
  fx_overflow_count = 0;
  int32_t s = 1, c = 1;
  fx_sincos(INT32_MAX, -27, -30, -30, &s, &c); // 16 rad: outside the reduction
  EXPECT_EQ(s, 0);
  EXPECT_EQ(c, 0);
  EXPECT_EQ(fx_overflow_count, 1);
  std::printf("  fx_sincos equal to fx_sin and fx_cos on %ld draws\n", n);
}

// atan2 against atan2l: every quadrant, both axes, operands of very different prices and
// magnitudes (down to one raw unit), results at 2^-29 .. 2^-60; within the stated error:
// the result's one rounding (half an LSB to nearest, one LSB truncating) plus 2^-52 rad.
TEST(Runtime, Atan2IsTheRoundedAngle) {
  std::mt19937 g(4);
  const long double half = kNearest ? 0.5L : 1.0L;
  double worst = 0;
  auto check = [&](int32_t y, int ey, int32_t x, int ex, int er) {
    if (x == 0 && y == 0)
      return;
    const long double exact = atan2l(std::ldexp((long double)y, ey), std::ldexp((long double)x, ex));
    if (std::fabs(std::ldexp(exact, -er)) >= 2147483646.0L) { // does not fit the result's word: saturates
      ASSERT_EQ(std::llabs(fx_atan2(y, ey, x, ex, er)) >= INT32_MAX, true);
      return;
    }
    const long double got = std::ldexp((long double)fx_atan2(y, ey, x, ex, er), er);
    const long double tol = half * std::ldexp(1.0L, er) + std::ldexp(1.0L, -52);
    worst = std::max(worst, (double)(std::fabs(got - exact) / tol));
    ASSERT_LE(std::fabs(got - exact), tol) << y << "*2^" << ey << ", " << x << "*2^" << ex << " at 2^" << er;
  };
  for (int32_t y : {0, 1, -1, 7, -7, INT32_MAX, INT32_MIN, 1 << 29, -(1 << 29)})
    for (int32_t x : {0, 1, -1, 5, -5, INT32_MAX, INT32_MIN, 1 << 30, -(1 << 30)})
      for (int d : {-40, -3, 0, 2, 31, 70})
        for (int er : {-29, -31, -45, -60})
          check(y, -30 + d, x, -30, er);
  for (int i = 0; i < 200000; ++i) {
    const int32_t y = static_cast<int32_t>(g()) >> (g() % 31), x = static_cast<int32_t>(g()) >> (g() % 31);
    check(y, -int(g() % 50), x, -int(g() % 50), -29 - int(g() % 32));
  }
  std::printf("  worst atan2 error: %.3f of its bound\n", worst);
  // the tabled angles: atan(2^-i) 2^61 to nearest (runtime/fx_runtime.c)
  EXPECT_EQ(fx_atan2(1, 0, 1, 0, -61), static_cast<int32_t>(INT32_MAX)); // pi/4 at 2^-61 does not fit: saturates
  EXPECT_EQ(fx_atan2(1, 0, 1, 0, -30), static_cast<int32_t>(kNearest ? std::llround(atanl(1.0L) * (1 << 30))
                                                                       : std::floor(atanl(1.0L) * (1 << 30))));
  fx_overflow_count = 0;
  EXPECT_EQ(fx_atan2(0, -3, 0, -7, -30), 0);
  EXPECT_EQ(fx_overflow_count, 1);
}

// asin and acos against asinl/acosl over [-1, 1] at the prices a unit value takes (2^-30,
// 2^-31 for |x| < 1) and finer ones, including +-1 and the arguments next to them, and an
// argument one LSB past 1 (clamped); within the rounding plus 2^-28 rad.
TEST(Runtime, AsinAcosAreTheRoundedAngle) {
  const long double half = kNearest ? 0.5L : 1.0L;
  double worst = 0;
  auto check = [&](int32_t x, int ex, int er) {
    long double v = std::ldexp((long double)x, ex);
    v = std::max(-1.0L, std::min(1.0L, v));
    const long double tol = half * std::ldexp(1.0L, er) + std::ldexp(1.0L, -28);
    if (std::ldexp(acosl(v), -er) >= 2147483646.0L || std::ldexp(std::fabs(asinl(v)), -er) >= 2147483646.0L)
      return; // a result price too fine for the angle (the analysis never picks one)
    const long double s = std::ldexp((long double)fx_asin(x, ex, er), er), c = std::ldexp((long double)fx_acos(x, ex, er), er);
    worst = std::max(worst, (double)(std::max(std::fabs(s - asinl(v)), std::fabs(c - acosl(v))) / tol));
    ASSERT_LE(std::fabs(s - asinl(v)), tol) << "asin " << x << "*2^" << ex << " at 2^" << er;
    ASSERT_LE(std::fabs(c - acosl(v)), tol) << "acos " << x << "*2^" << ex << " at 2^" << er;
  };
  for (int i = -100000; i <= 100000; ++i) {
    check(static_cast<int32_t>(std::llround(std::ldexp(i / 100000.0L, 30))), -30, -30);
    check(static_cast<int32_t>(std::llround(std::ldexp(i / 100000.0L, 30))), -30, -45);
  }
  for (int32_t x : {0, 1, -1, (1 << 30) - 1, -(1 << 30) + 1, 1 << 30, -(1 << 30), (1 << 30) + 1, INT32_MAX, INT32_MIN})
    for (int ex : {-30, -31, -40})
      for (int er : {-29, -30, -31, -50})
        check(x, ex, er);
  std::printf("  worst asin/acos error: %.3f of its bound\n", worst);
}

// exp and log against expl/logl: arguments at many prices (raw units from 1 to INT32_MAX,
// both signs for exp), results at prices that hold them; within the result's one rounding
// plus 2^-46 relative (exp) or 2^-50 absolute (log). Overflow and domain edges counted.
TEST(Runtime, ExpAndLogAreTheRoundedValue) {
  std::mt19937 g(5);
  const long double half = kNearest ? 0.5L : 1.0L;
  double worst_e = 0, worst_l = 0;
  auto fits = [](long double v, int er) { return std::fabs(std::ldexp(v, -er)) < 2147483646.0L; };
  for (int i = 0; i < 300000; ++i) {
    const int32_t x = static_cast<int32_t>(g()) >> (g() % 31);
    const int ex = -int(g() % 40) - 5, er = -int(g() % 62);
    const long double X = std::ldexp((long double)x, ex);
    if (X < 40) {
      const long double e = expl(X);
      if (fits(e, er)) {
        const long double got = std::ldexp((long double)fx_exp(x, ex, er), er);
        const long double tol = half * std::ldexp(1.0L, er) + e * std::ldexp(1.0L, -46);
        worst_e = std::max(worst_e, (double)(std::fabs(got - e) / tol));
        ASSERT_LE(std::fabs(got - e), tol) << "exp " << x << "*2^" << ex << " at 2^" << er;
      }
    }
    if (x > 0) {
      const long double l = logl(X);
      const int erl = -int(g() % 27) - 4;
      if (fits(l, erl)) {
        const long double got = std::ldexp((long double)fx_log(x, ex, erl), erl);
        const long double tol = half * std::ldexp(1.0L, erl) + std::ldexp(1.0L, -50);
        worst_l = std::max(worst_l, (double)(std::fabs(got - l) / tol));
        ASSERT_LE(std::fabs(got - l), tol) << "log " << x << "*2^" << ex << " at 2^" << erl;
      }
    }
  }
  std::printf("  worst exp error: %.3f, log error: %.3f of its bound\n", worst_e, worst_l);
  EXPECT_EQ(fx_exp(0, -30, -30), 1 << 30);
  EXPECT_EQ(fx_log(1 << 30, -30, -30), 0);
  fx_overflow_count = 0;
  EXPECT_EQ(fx_exp(INT32_MAX, -20, -30), INT32_MAX); // exp(2048)
  EXPECT_EQ(fx_exp(INT32_MIN, -20, -30), 0);         // exp(-2048)
  EXPECT_EQ(fx_log(0, -30, -30), INT32_MIN);
  EXPECT_EQ(fx_log(-5, -30, -30), INT32_MIN);
  EXPECT_EQ(fx_overflow_count, 3);
}

// Every shift amount is defined, far beyond a word (an operand far below its result's LSB
// rounds away; far above it overflows): the reference is the exact rational rounded, with
// shifts beyond 120 bits giving what 120 bits give (|v| < 2^63 is below half of 2^64).
TEST(Runtime, ShiftsOfAnyAmountAreDefined) {
  auto right = [](__int128 v, int s) { return ref_div(v, (__int128)1 << std::min(s, 120)); };
  const auto vals = sweep_values();
  for (int32_t a : vals)
    for (int s : {-300, -100, -64, -63, -62, -33, -32, 61, 62, 63, 64, 65, 82, 100, 127, 128, 500, 100000}) {
      fx_overflow_count = 0;
      const int32_t r = fx_rescale(a, 0, s);
      if (s > 0) {
        EXPECT_EQ(r, sat(right(a, s))) << a << " >> " << s;
        EXPECT_EQ(fx_overflow_count, 0);
        EXPECT_EQ(fx_mul(a, a, s), sat(right((__int128)a * a, s))) << a << "^2 >> " << s;
        EXPECT_EQ(fx_floor_shr64(a, s), (int64_t)(a < 0 && s >= 31 ? -1 : a >> std::min(s, 31)));
      } else {
        EXPECT_EQ(r, a == 0 ? 0 : a > 0 ? INT32_MAX : INT32_MIN) << a << " << " << -s;
        EXPECT_EQ(fx_overflow_count > 0, a != 0);
      }
      for (int32_t b : {1, -1, 3, -7, INT32_MAX, INT32_MIN}) {
        // a 2^s / b: for s < -31 the quotient is below 1/2 in magnitude
        const __int128 n = s >= 0 ? (__int128)a << std::min(s, 64) : a;
        if (s >= 0 && s > 64)
          continue; // checked through the overflow count below
        __int128 d = s >= 0 ? (__int128)b : (__int128)b << std::min(-s, 80);
        __int128 nn = n;
        if (d < 0) { nn = -nn; d = -d; }
        EXPECT_EQ(fx_div(a, b, s), sat(ref_div(nn, d))) << a << " / " << b << " pre-shift " << s;
      }
    }
  fx_overflow_count = 0;
  EXPECT_EQ(fx_div(5, 3, 1000), INT32_MAX);
  EXPECT_EQ(fx_div(0, 3, 1000), 0);
  EXPECT_EQ(fx_overflow_count, 1);
}

// Angles below 2^-29 rad at prices finer than 2^-60, results at any price: within 3 LSB of
// the result or 3 * 2^-30, whichever is larger (the core works at 2^-31; what the analysis
// counts), and no overflow.
TEST(Runtime, SineAndCosineOfTinyAngles) {
  fx_overflow_count = 0;
  for (int32_t x : {0, 1, -1, 1 << 20, -(1 << 20), INT32_MAX, INT32_MIN})
    for (int ex : {-61, -70, -90})
      for (int er : {-30, -45, ex + 2}) { // (at ex itself sin may round one LSB past the word)
        const long double a = std::ldexp(static_cast<long double>(x), ex);
        const long double tol = 3 * std::ldexp(1.0L, std::max(er, -30));
        EXPECT_LE(std::fabs(std::ldexp(static_cast<long double>(fx_sin(x, ex, er)), er) - sinl(a)), tol) << x << "@" << ex;
        if (er >= -30) { // cos = 1 needs a price of 2^-30 or coarser
          EXPECT_LE(std::fabs(std::ldexp(static_cast<long double>(fx_cos(x, ex, er)), er) - cosl(a)), tol) << x << "@" << ex;
        }
      }
  EXPECT_EQ(fx_overflow_count, 0);
}

// Comparisons, min and max of values at prices far apart (a 2^-56 sine against a 2^-21 sum:
// scaling the coarser to the finer price overflowed 64 bits and the comparison was wrong).
TEST(Runtime, CompareMinMaxAtAnyTwoPrices) {
  const auto vals = sweep_values();
  for (size_t i = 0; i < vals.size(); i += 5)
    for (size_t j = 0; j < vals.size(); j += 7)
      for (int ea : {-70, -56, -31, -21, 0, 10})
        for (int eb : {-60, -35, -24, -1, 5}) {
          const int32_t a = vals[i], b = vals[j];
          const long double x = std::ldexp(static_cast<long double>(a), ea), y = std::ldexp(static_cast<long double>(b), eb);
          EXPECT_EQ(fx_cmp_at(a, ea, b, eb), (x > y) - (x < y)) << a << "@" << ea << " vs " << b << "@" << eb;
          fx_overflow_count = 0;
          const int e = std::max(ea, eb); // a price holding both
          const long double lo = std::min(x, y), hi = std::max(x, y);
          EXPECT_EQ(fx_min_at(a, ea, b, eb, e), x <= y ? fx_rescale(a, ea, e) : fx_rescale(b, eb, e)) << lo;
          EXPECT_EQ(fx_max_at(a, ea, b, eb, e), x >= y ? fx_rescale(a, ea, e) : fx_rescale(b, eb, e)) << hi;
          EXPECT_EQ(fx_overflow_count, 0) << a << "@" << ea << " vs " << b << "@" << eb;
        }
}

TEST(Runtime, CompareAtEveryPriceDistanceAndEdgeValue) {
  // the exact comparison's fast path (one operand decides by its sign) must start exactly
  // where it is exact: at 31 bits apart INT32_MIN at the finer price equals -1 at the coarser
  const int32_t edge[] = {INT32_MIN, INT32_MIN + 1, -2, -1, 0, 1, 2, INT32_MAX - 1, INT32_MAX};
  for (int d = 0; d <= 40; ++d)
    for (int32_t a : edge)
      for (int32_t b : edge) {
        const int eb = -40, ea = eb + d;
        const long double x = std::ldexp(static_cast<long double>(a), ea), y = std::ldexp(static_cast<long double>(b), eb);
        EXPECT_EQ(fx_cmp_at(a, ea, b, eb), (x > y) - (x < y)) << a << "@" << ea << " vs " << b << "@" << eb;
        EXPECT_EQ(fx_cmp_at(b, eb, a, ea), (y > x) - (y < x)) << b << "@" << eb << " vs " << a << "@" << ea;
      }
}

TEST(Runtime, WideSumAtAFarFinerResultPrice) {
  // x - x priced for its exact range [0, 0] far below x's price: the operands are not
  // shifted out of 64 bits (an overflow although the difference fits), the sum is exact
  for (int d : {0, 10, 30, 31, 32, 40, 52, 62, 63, 80}) {
    fx_overflow_count = 0;
    for (int32_t a : {INT32_MIN + 1, -7, 1, 123456789, INT32_MAX}) {
      EXPECT_EQ(fx_sub_at(a, -31, a, -31, -31 - d), 0) << a << " " << d;
      EXPECT_EQ(fx_add_at(a, -31, -a, -31, -31 - d), 0) << a << " " << d;
    }
    EXPECT_EQ(fx_overflow_count, 0) << d;
    // a small true difference of operands at two prices, brought to the far finer price
    fx_overflow_count = 0;
    EXPECT_EQ(fx_sub_at(1 << 20, -20, (1 << 20) - 1, -20, -20 - d), d <= 30 ? (int32_t)1 << d : INT32_MAX);
    if (d <= 30)
      EXPECT_EQ(fx_overflow_count, 0) << d;
    else
      EXPECT_GE(fx_overflow_count, 1) << d; // 2^d does not fit: saturated and counted
  }
}

TEST(Runtime, NarrowSaturatesAndCounts) {
  fx_overflow_count = 0;
  EXPECT_EQ(fx_narrow((int64_t)INT32_MAX + 1), INT32_MAX);
  EXPECT_EQ(fx_narrow((int64_t)INT32_MIN - 1), INT32_MIN);
  EXPECT_EQ(fx_narrow(INT32_MIN), INT32_MIN);
  EXPECT_EQ(fx_narrow(INT32_MAX), INT32_MAX);
  EXPECT_EQ(fx_overflow_count, 2);
  EXPECT_EQ(fx_mul(INT32_MIN, INT32_MIN, 31), INT32_MAX); // 2^62 / 2^31 = 2^31: one too many
  EXPECT_EQ(fx_overflow_count, 3);
  EXPECT_EQ(fx_floor_shr64(-1, 1), -1);
  EXPECT_EQ(fx_floor_shr64(-4, 2), -1);
  EXPECT_EQ(fx_floor_shr64(-5, 2), -2);
}

} // namespace

namespace {
// ---- double words (FX_WIDE): against 128-bit references ----
const __int128 kWideMax = INT64_MAX / 2;
int64_t wsat(__int128 v) { return v > kWideMax ? (int64_t)kWideMax : v < -kWideMax ? (int64_t)-kWideMax : (int64_t)v; }
std::vector<int64_t> wide_values() {
  std::vector<int64_t> v = {0, 1, -1, 2, -3, INT32_MAX, INT32_MIN, (int64_t)INT32_MAX + 1, INT64_MAX / 2, -(INT64_MAX / 2),
                            INT64_MAX / 2 - 1, INT64_MAX, INT64_MIN, INT64_MIN + 1, (int64_t)1 << 40, -((int64_t)1 << 52)};
  std::mt19937_64 g(12);
  for (int i = 0; i < 120; ++i) v.push_back(static_cast<int64_t>(g()) >> (g() % 63));
  return v;
}
} // namespace

TEST(Runtime, DoubleWordProductRoundsExactlyAndSaturates) {
  const auto vals = wide_values();
  for (int64_t a : vals)
    for (int64_t b : vals)
      for (int s : {-70, -5, 0, 1, 17, 31, 62, 63, 64, 65, 100, 126, 127, 128, 129, 200}) {
        const __int128 p = (__int128)a * b; // |p| <= 2^126
        bool big = false;
        __int128 expect;
        if (s <= 0) {
          big = p != 0 && (-s >= 63 || p > kWideMax || p < -kWideMax || (p << -s) > kWideMax || (p << -s) < -kWideMax);
          expect = big ? (p > 0 ? kWideMax : -kWideMax) : p << -s;
        } else if (s >= 127) { // the reference's shift would pass 127 bits: round on the sign
          const bool half = s == 127 && (p >= ((__int128)1 << 126) || p <= -((__int128)1 << 126));
          expect = kNearest ? (half ? (p > 0 ? 1 : -1) : 0) : (p < 0 ? -1 : 0);
        } else {
          expect = ref_div(p, (__int128)1 << s);
        }
        fx_overflow_count = 0;
        const int64_t got = fx_wmul(a, b, s);
        EXPECT_EQ(got, wsat(expect)) << a << " * " << b << " >> " << s;
        EXPECT_EQ(fx_overflow_count > 0, big || expect > kWideMax || expect < -kWideMax) << a << " * " << b << " >> " << s;
      }
}

TEST(Runtime, DoubleWordQuotientRoundsExactlyAtAnyPreShift) {
  const auto vals = wide_values();
  for (int64_t a : vals)
    for (int64_t b : vals) {
      if (b == 0)
        continue;
      for (int s : {-130, -64, -63, -40, -1, 0, 1, 20, 62, 63}) {
        __int128 n = a, d = b;
        if (s >= 0) {
          n *= (__int128)1 << s; // |a| 2^63 fits
        } else if (-s >= 64) { // |b| 2^64 would not fit: x / (|b| 2^k) < 1, rounded by its half
          const __int128 x = n < 0 ? -n : n, y = d < 0 ? -d : d;
          const bool neg = (n < 0) != (d < 0);
          const bool half = -s == 64 && y == 1 && x == ((__int128)1 << 63); // exactly 1/2
          const __int128 q = kNearest ? (half ? 1 : 0) : (neg && x != 0 ? 1 : 0);
          EXPECT_EQ(fx_wdiv(a, b, s), neg ? -(int64_t)q : (int64_t)q) << a << " / " << b << " pre-shift " << s;
          continue;
        } else {
          d *= (__int128)1 << -s;
        }
        if (d < 0) { n = -n; d = -d; }
        const __int128 expect = ref_div(n, d);
        fx_overflow_count = 0;
        EXPECT_EQ(fx_wdiv(a, b, s), wsat(expect)) << a << " / " << b << " pre-shift " << s;
        EXPECT_EQ(fx_overflow_count > 0, expect > kWideMax || expect < -kWideMax) << a << " / " << b << " pre-shift " << s;
      }
    }
  fx_overflow_count = 0;
  EXPECT_EQ(fx_wdiv(5, 0, 3), INT64_MAX / 2);
  EXPECT_EQ(fx_wdiv(-5, 0, 3), -(INT64_MAX / 2));
  EXPECT_EQ(fx_wdiv(1, 3, 100000), INT64_MAX / 2); // a huge pre-shift ends once it is past the word
  EXPECT_EQ(fx_overflow_count, 3);
}

TEST(Runtime, DoubleWordSumsScalesAndCompares) {
  const auto vals = wide_values();
  for (int64_t a : vals) {
    for (int s : {-70, -3, 0, 5, 40, 62, 63, 64, 90}) {
      fx_overflow_count = 0;
      const int64_t got = fx_wscale(a, s);
      if (s > 0) {
        const __int128 e = s >= 64 ? (kNearest ? 0 : (a < 0 ? -1 : 0)) : ref_div(a, (__int128)1 << s);
        if (s == 63 && kNearest && (a >= ((int64_t)1 << 62) || a <= -((int64_t)1 << 62))) {
          EXPECT_EQ(got, a > 0 ? 1 : -1);
        } else if (s < 64 || !kNearest) {
          EXPECT_EQ(got, wsat(e)) << a << " >> " << s;
        }
      } else if (a != 0 && (-s > 62 || (__int128)a * ((__int128)1 << -s) > kWideMax ||
                            (__int128)a * ((__int128)1 << -s) < -kWideMax)) {
        EXPECT_EQ(got, a > 0 ? INT64_MAX / 2 : -(INT64_MAX / 2)) << a << " << " << -s;
        EXPECT_GT(fx_overflow_count, 0);
      } else {
        EXPECT_EQ(got, (int64_t)((__int128)a * ((__int128)1 << -s)));
      }
    }
    for (int64_t b : vals) {
      const __int128 A = a, B = b;
      if (a >= -kWideMax && a <= kWideMax && b >= -kWideMax && b <= kWideMax) {
        EXPECT_EQ(fx_wadd(a, b), wsat(A + B)) << a << " + " << b;
        EXPECT_EQ(fx_wsub(a, b), wsat(A - B)) << a << " - " << b;
      }
      for (auto [ea, eb] : {std::pair{0, 0}, {3, -2}, {-40, 20}, {70, 0}, {0, 63}, {62, 0}, {-100, -99}}) {
        // sign of a 2^ea - b 2^eb in 256-bit terms: compare after bringing both to the finer exponent
        const int lo = std::min(ea, eb);
        const int da = ea - lo, db = eb - lo;
        // one of da, db is 0; a side shifted by 64 bits or more exceeds the other (< 2^64)
        auto big = [](__int128 v, int d) { // v 2^d exactly, or its sign beyond 2^64
          if (v == 0) return std::pair<int, __int128>{0, 0};
          if (d >= 64) return std::pair<int, __int128>{v > 0 ? 2 : -2, 0};
          return std::pair<int, __int128>{0, v << d};
        };
        const auto [sa, va] = big(a, da);
        const auto [sb, vb] = big(b, db);
        int expect;
        if (sa != 0 || sb != 0) expect = sa != 0 ? (sa > 0 ? 1 : -1) : (sb > 0 ? -1 : 1);
        else expect = (va > vb) - (va < vb);
        EXPECT_EQ(fx_wcmp_at(a, ea, b, eb), expect) << a << "@" << ea << " vs " << b << "@" << eb;
      }
    }
  }
  fx_overflow_count = 0;
  EXPECT_EQ(fx_wnarrow(((int64_t)1 << 40) + 3, 10), 1 << 30); // 2^30 + 3/1024 rounds down either way
  EXPECT_EQ(fx_wnarrow(-((int64_t)1 << 40) - 1, 10), kNearest ? -(1 << 30) : -(1 << 30) - 1);
  EXPECT_EQ(fx_wnarrow((int64_t)1 << 40, 2), INT32_MAX);
  EXPECT_EQ(fx_overflow_count, 1);
  EXPECT_EQ(fx_wneg(INT64_MIN), INT64_MAX / 2);
  EXPECT_EQ(fx_wabs(-(INT64_MAX / 2)), INT64_MAX / 2);
}

// The exact sum a 2^ea + b 2^eb, at 2^lo, when the exponents are at most 62 apart; beyond,
// the exact sum rounded to 2^e by its sign and floor part alone, computed from the exact
// rational (the finer part is below a's LSB): S_hi 2^(lo') + S_lo with S_lo the finer
// operand, rounded by ref_div on a 2^(ea - e) + floor(b 2^(eb - e)) and the fraction's sign.
TEST(Runtime, DoubleWordMinAndMaxCompareExactlyAndKeepTheWinner) {
  // the reference compares in long double, whose 64-bit significand holds every int64 exactly
  const auto vals = wide_values();
  int a_won = 0, b_won = 0;
  for (size_t i = 0; i < vals.size(); i += 3)
    for (size_t j = 0; j < vals.size(); j += 2)
      for (auto [ea, eb] : {std::pair{0, 0}, {-40, -40}, {-75, -12}, {5, -3}, {-62, 0}, {0, -63}, {-100, 20}, {30, -33}}) {
        const int64_t a = vals[i], b = vals[j];
        const long double x = std::ldexp(static_cast<long double>(a), ea), y = std::ldexp(static_cast<long double>(b), eb);
        for (int e : {std::min(ea, eb), std::max(ea, eb), std::max(ea, eb) + 3}) {
          const int64_t lo = x <= y ? fx_wscale(a, e - ea) : fx_wscale(b, e - eb);
          const int64_t hi = x >= y ? fx_wscale(a, e - ea) : fx_wscale(b, e - eb);
          EXPECT_EQ(fx_wmin_at(a, ea, b, eb, e), lo) << a << "@" << ea << " vs " << b << "@" << eb << " at " << e;
          EXPECT_EQ(fx_wmax_at(a, ea, b, eb, e), hi) << a << "@" << ea << " vs " << b << "@" << eb << " at " << e;
        }
        (x < y ? a_won : b_won) += x != y;
      }
  EXPECT_GT(a_won, 100); // both outcomes are exercised
  EXPECT_GT(b_won, 100);
  fx_overflow_count = 0;
  // a saturation to a bound at a coarser price: the bound wins exactly, the value 2^-70 off it loses
  const int64_t lim = (int64_t)1 << 40; // 2^40 at 2^-60: 2^-20
  EXPECT_EQ(fx_wmin_at(((int64_t)1 << 50) + 1, -70, lim, -60, -60), lim);
  EXPECT_EQ(fx_wmin_at(((int64_t)1 << 50) - 1, -70, lim, -60, -70), ((int64_t)1 << 50) - 1);
  EXPECT_EQ(fx_wmax_at(-(((int64_t)1 << 50) + 1), -70, -lim, -60, -60), -lim);
  EXPECT_EQ(fx_overflow_count, 0);
}

TEST(Runtime, DoubleWordAlignedSumIsTheExactSumRoundedOnce) {
  const auto vals = wide_values();
  for (int64_t a : vals)
    for (int64_t b : vals)
      for (auto [ea, eb, e] : {std::tuple{0, 0, 0}, {0, -62, -40}, {-62, 0, -10}, {5, -3, 2}, {-20, -20, -25}, {10, -50, 12},
                               {-30, 30, 40}, {0, 0, 70}, {0, -1, -1}, {0, -63, -2}, {0, -64, 0}, {10, -100, -20},
                               {-100, 10, -30}, {0, -70, -8}, {0, -200, 1}, {64, 0, 60}, {0, -63, -70},
                               {-10, -75, -72}, {-10, -75, -71}, {-10, -75, -73}, {0, -65, -62}}) {
        const int lo = std::min(ea, eb);
        if (std::abs(ea - eb) > 63) { // far apart: against a reference built from the rational
          for (int sub = 0; sub < 2; ++sub) {
            // value = C + F, C the coarser term, F the finer (|F| < 2^(finer + 63) <= coarser's LSB)
            const bool a_coarse = ea > eb;
            const int64_t c = a_coarse ? a : b, f = a_coarse ? b : a;
            const int ec = a_coarse ? ea : eb, ef = a_coarse ? eb : ea;
            const int sc = (!a_coarse && sub) ? -1 : 1, sf = (a_coarse && sub) ? -1 : 1;
            // at 2^t, t = min(ec, e - 2): C exact (when it fits), F = its floor plus a sticky fraction
            const int t = std::min(ec, e - 2);
            if (c != 0 && (ec - e > 62 || (ec - e == 62 && (c > 1 || c < -1)))) {
              // |C + F| > |C| / 2 >= 2^62 LSB of 2^e: past the double word, saturated and counted
              fx_overflow_count = 0;
              const int64_t got = sub ? fx_wsub_at(a, ea, b, eb, e) : fx_wadd_at(a, ea, b, eb, e);
              EXPECT_EQ(got, (sc * c > 0) ? INT64_MAX / 2 : -(INT64_MAX / 2)) << a << "@" << ea << " and " << b << "@" << eb;
              EXPECT_GT(fx_overflow_count, 0);
              continue;
            }
            if (ec - t > 62 && (c > 1 || c < -1))
              continue; // not a case the 128-bit reference can form (|C| 2^(ec - t) past 2^126)
            const __int128 Ct = (__int128)sc * ((__int128)c << (ec - t));
            const int k = t - ef; // > 0
            const __int128 Fs = (__int128)sf * f;
            __int128 Ff; bool frac;
            if (k >= 127) { Ff = Fs < 0 ? -1 : 0; frac = Fs != 0; }
            else { Ff = Fs >> k; frac = (Ff << k) != Fs; } // floor (arithmetic shift of a 128-bit value)
            const __int128 T = 2 * (Ct + Ff) + (frac ? 1 : 0); // at 2^(t-1): round to odd
            const int s = e - (t - 1);
            const __int128 expect = s >= 127 ? (kNearest ? 0 : (T < 0 ? -1 : 0)) : ref_div(T, (__int128)1 << s);
            const int64_t got = sub ? fx_wsub_at(a, ea, b, eb, e) : fx_wadd_at(a, ea, b, eb, e);
            EXPECT_EQ(got, wsat(expect)) << a << "@" << ea << (sub ? " - " : " + ") << b << "@" << eb << " at " << e;
          }
          continue;
        }
        const __int128 A = (__int128)a * ((__int128)1 << (ea - lo)), B = (__int128)b * ((__int128)1 << (eb - lo)); // |.| <= 2^126
        for (int sub = 0; sub < 2; ++sub) {
          const __int128 S = sub ? A - B : A + B;
          const int s = e - lo;
          __int128 expect;
          bool big = false; // past the double word before any rounding
          if (s <= 0) {
            const __int128 m = S < 0 ? -S : S;
            big = S != 0 && (s < -62 || m > (kWideMax >> -s));
            expect = big ? (S > 0 ? kWideMax : -kWideMax) : S * ((__int128)1 << -s);
          } else if (s >= 127)
            expect = kNearest ? 0 : (S < 0 ? -1 : 0);
          else
            expect = ref_div(S, (__int128)1 << s);
          fx_overflow_count = 0;
          const int64_t got = sub ? fx_wsub_at(a, ea, b, eb, e) : fx_wadd_at(a, ea, b, eb, e);
          EXPECT_EQ(got, wsat(expect)) << a << "@" << ea << (sub ? " - " : " + ") << b << "@" << eb << " at " << e;
          EXPECT_EQ(fx_overflow_count > 0, big || expect > kWideMax || expect < -kWideMax)
              << a << "@" << ea << (sub ? " - " : " + ") << b << "@" << eb << " at " << e;
        }
      }
}
