// transfer_test.cpp: a test per transfer function. For every operation of ir/Ops.def, a
// kernel written as textual IR (no Clang) that applies it; on random inputs inside the
// annotated ranges, the reference interpreter's exact (long double) result lies in the range
// the range stage gives the kernel's result, and the fixed-point execution at the plan's
// prices stays within the roundoff stage's error bound, under both roundings. An operation
// without a case fails the coverage test by name.
#include "exec/Exec.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using fx::scale::Rounding;

struct Case {
  const char *op;   // the operation under test (Ops.def name)
  const char *body; // the kernel k's return expression, over x, y (reals) and n (an int)
};

// x in [-2, 2], y in [0.5, 4], n in [-5, 5].
const Case kCases[] = {
    {"const", "0.3"},
    {"load", "x"},
    {"neg", "neg(x)"},
    {"add", "add(x, y)"},
    {"sub", "sub(mul(x, 0.001), y)"},
    {"mul", "mul(x, y)"},
    {"div", "div(x, y)"},
    {"sin", "sin(x)"},
    {"cos", "cos(add(x, y))"},
    {"sqrt", "sqrt(y)"},
    {"fabs", "fabs(x)"},
    {"min", "min(x, y)"},
    {"max", "max(x, sub(y, 3.0))"},
    {"atan2", "atan2(x, y)"},
    {"asin", "asin(mul(x, 0.45))"},
    {"acos", "acos(mul(x, 0.45))"},
    {"exp", "exp(x)"},
    {"log", "log(y)"},
    {"lt", "select(lt(x, sub(y, 2.0)), x, y)"},
    {"le", "select(le(x, 0.0), neg(x), mul(x, 0.5))"},
    {"gt", "select(gt(x, y), 1.0, mul(y, 0.25))"},
    {"ge", "select(ge(n, 2), x, y)"},
    {"eq", "select(eq(n, 0), y, x)"},
    {"ne", "select(ne(n, 3), add(x, 1.0), 0.5)"},
    {"and", "select(and(lt(x, 0.0), gt(y, 1.0)), x, y)"},
    {"or", "select(or(lt(x, -1.0), gt(n, 2)), y, x)"},
    {"not", "select(not(lt(x, 0.5)), x, 0.0)"},
    {"toreal", "mul(toreal(n), 0.25)"},
    {"toint", "toreal(toint(mul(x, 3.0)))"},
    {"call", "call h(x, y)"},
    {"assume", "assume(mul(x, 0.25), -0.5, 0.5)"},
    {"select", "select(gt(x, 0.0), x, neg(x))"},
};

std::string kernel(const Case &c) {
  return std::string("func h(a: real, b: real) -> real {\n  return sub(mul(a, b), a)\n}\n"
                     "kernel k(x: real range(-2, 2), y: real range(0.5, 4), n: int range(-5, 5)) -> real {\n"
                     "  return ") +
         c.body + "\n}\n";
}

void check(const Case &c, Rounding rounding) {
  const char *mode = rounding == Rounding::Nearest ? " (nearest)" : " (truncate)";
  auto a = fxtest::analyse_ir(kernel(c), rounding);
  ASSERT_TRUE(a->ok) << c.op << mode;
  const int ret = a->key("k::return");
  ASSERT_GE(ret, 0) << c.op;
  const fx::ranges::ValueRange &v = a->r.values[ret];
  ASSERT_TRUE(std::isfinite(v.err)) << c.op << mode;
  fx::exec::Machine exact(*a->m, a->r, fx::exec::Mode::Exact);
  fx::exec::Machine fixed(*a->m, a->r, fx::exec::Mode::Fixed, &a->pricing);
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> ux(-2, 2), uy(0.5, 4);
  std::uniform_int_distribution<int> un(-5, 5);
  const double slack = 1e-12 * std::max(1.0, v.range.mag()); // long double against interval bounds in double
  double worst = 0;
  for (int t = 0; t < 2000; ++t) {
    // the corners first, then inside
    const double x = t < 8 ? (t & 1 ? 2.0 : -2.0) : ux(g), y = t < 8 ? (t & 2 ? 4.0 : 0.5) : uy(g);
    const double n = t < 8 ? (t & 4 ? 5 : -5) : un(g);
    const double e = fxtest::value(exact.call("k", {}, {x, y, n})), q = fxtest::value(fixed.call("k", {}, {x, y, n}));
    EXPECT_GE(e, v.range.lo - slack) << c.op << mode << " at x=" << x << " y=" << y << " n=" << n;
    EXPECT_LE(e, v.range.hi + slack) << c.op << mode << " at x=" << x << " y=" << y << " n=" << n;
    worst = std::max(worst, std::fabs(q - e));
  }
  EXPECT_LE(worst, v.err) << c.op << mode;
  EXPECT_EQ(fixed.overflows(), 0) << c.op << mode;
  EXPECT_EQ(fixed.assumption_violations(), 0) << c.op << mode;
}

TEST(Transfer, EveryOperationHasACase) {
  std::set<std::string> covered;
  for (const Case &c : kCases) {
    auto a = fxtest::analyse_ir(kernel(c));
    ASSERT_TRUE(a->ok) << c.op;
    bool applied = false; // the case really applies its operation
    for (int i = 0; i < a->m->expr_count(); ++i) {
      covered.insert(fx::ir::op_name(a->m->expr(i)->op));
      applied = applied || c.op == std::string(fx::ir::op_name(a->m->expr(i)->op));
    }
    EXPECT_TRUE(applied) << c.op;
  }
  for (int i = 0; i < fx::ir::kOpCount; ++i)
    EXPECT_TRUE(covered.count(fx::ir::op_name(static_cast<fx::ir::Op>(i)))) << "no case applies " << fx::ir::op_name(static_cast<fx::ir::Op>(i));
}

TEST(Transfer, RangesAndErrorBoundsHoldUnderRoundToNearest) {
  for (const Case &c : kCases)
    check(c, Rounding::Nearest);
}

TEST(Transfer, RangesAndErrorBoundsHoldUnderTruncation) {
  for (const Case &c : kCases)
    check(c, Rounding::Truncate);
}

} // namespace

namespace {
// k(x) by the reference interpreter, exact and in fixed point under the analysis' prices.
std::pair<double, double> exact_and_fixed(const fxtest::Analysed &a, double x) {
  fx::exec::Machine exact(*a.m, a.r, fx::exec::Mode::Exact);
  fx::exec::Machine fixed(*a.m, a.r, fx::exec::Mode::Fixed, &a.pricing);
  return {fxtest::value(exact.call("k", {}, {x})), fxtest::value(fixed.call("k", {}, {x}))};
}

// A truncation to an integer of a rounded real: 0.7 is held as 0.70000000018626 at 2^-31, so
// (int)(10 x) is 7 in fixed point where the exact value 6.9999999999999996 truncates to 6. The
// error bound of the integer, and of the real made from it, must cover that jump.
TEST(Transfer, ATruncationThatRoundingMovesIsBounded) {
  auto a = fxtest::analyse_ir("kernel k(x: real range(0, 0.99)) -> real {\n"
                              "  var i: int = toint(mul(x, 10.0))\n"
                              "  return mul(toreal(i), 0.5)\n}\n");
  ASSERT_TRUE(a->ok);
  const auto [e, q] = exact_and_fixed(*a, 0.7);
  EXPECT_EQ(e, 3.0);
  EXPECT_EQ(q, 3.5); // the jump is real
  EXPECT_GE(a->r.values[a->key("k::i")].err, 1.0);
  EXPECT_GE(a->r.values[a->key("k::return")].err, std::fabs(q - e));
}

// A truncating integer quotient of such an integer: (int)(10 x) is 7 in fixed point where the
// exact value truncates to 6 (above), and 7 / 7 is 1 where 6 / 7 is 0. The quotient's bound
// must cover the jump (it was 0: the integer division's transfer skipped the operand's error).
TEST(Transfer, AQuotientOfAMovedTruncationIsBounded) {
  auto a = fxtest::analyse_ir("kernel k(x: real range(0, 0.99)) -> real {\n"
                              "  var i: int = toint(mul(x, 10.0))\n"
                              "  var j: int = div(i, 7)\n"
                              "  return toreal(j)\n}\n");
  ASSERT_TRUE(a->ok);
  const auto [e, q] = exact_and_fixed(*a, 0.7);
  EXPECT_EQ(e, 0.0);
  EXPECT_EQ(q, 1.0); // the jump is real
  EXPECT_GE(a->r.values[a->key("k::j")].err, 1.0);
  EXPECT_GE(a->r.values[a->key("k::return")].err, std::fabs(q - e));
}

// An index that rounding can move makes the emitted code read another cell: refused.
TEST(Transfer, AnIndexThatRoundingCanMoveIsAFinding) {
  auto a = fxtest::analyse_ir("global t: real[10] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}\n"
                              "kernel k(x: real range(0, 0.99)) -> real {\n"
                              "  return t[toint(mul(x, 10.0))]\n}\n");
  EXPECT_FALSE(a->ok);
  bool found = false;
  for (const fx::Diag &d : a->diags.items)
    found = found || (d.id == fx::FindingId::Domain && d.message.find("index") != std::string::npos && d.loc.line == 3);
  EXPECT_TRUE(found);
}
} // namespace
