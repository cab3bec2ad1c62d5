// align_test.cpp: the alignment plan (scale::Align), the one place scaling is decided: each
// form of an operation and what an addend's alignment loses, on kernels through the whole
// pipeline, and the conversions scale defines for emit (ratio, quantise, raw ranges).
#include "scale/Scale.h"
#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using fx::ir::Op;
using fx::scale::Align;
using fx::scale::Form;

// The seen expressions of an operation, in source order.
std::vector<const fx::ir::Expr *> of_op(const fxtest::Analysed &a, Op op) {
  std::vector<const fx::ir::Expr *> out;
  for (int i = 0; i < a.m->expr_count(); ++i)
    if (a.m->expr(i)->op == op && a.r.exprs[i].seen)
      out.push_back(a.m->expr(i));
  return out;
}

int exp_of(const fxtest::Analysed &a, const fx::ir::Expr *e) { return a.plan.exprs[e->id].exp; }

// The one whose right operand loads variable `name`, or is a constant (name empty).
const fx::ir::Expr *with_right(const std::vector<const fx::ir::Expr *> &es, const std::string &name) {
  for (const fx::ir::Expr *e : es) {
    const fx::ir::Expr *b = e->args[1];
    if (name.empty() ? b->op == Op::Const : b->op == Op::Load && b->place.root->name == name)
      return e;
  }
  return nullptr;
}

TEST(Align, SumsInTheWordUnlessAnOperandCannotBeHeldThere) {
  auto a = fxtest::analyse(R"(
FX_KERNEL double f(double x FX_RANGE(0, 1000), double y FX_RANGE(0, 1000)) {
  const double s = x + y;
  const double d = fx::range(x - y, -1, 1);
  return s + d;
}
)");
  ASSERT_TRUE(a->ok);
  const auto adds = of_op(*a, Op::Add), subs = of_op(*a, Op::Sub);
  ASSERT_EQ(adds.size(), 2u);
  ASSERT_EQ(subs.size(), 1u);
  const Align &sum = a->plan.align[adds[0]->id];
  EXPECT_EQ(sum.form, Form::Word); // both operands brought to the sum's price
  EXPECT_EQ(sum.ops[0].exp, exp_of(*a, adds[0]));
  EXPECT_EQ(sum.ops[1].exp, exp_of(*a, adds[0]));
  EXPECT_EQ(sum.ops[0].bits, exp_of(*a, adds[0]) - exp_of(*a, adds[0]->args[0]));
  // x - y assumed in [-1, 1]: priced for that range, where 1000 does not fit the word
  const Align &diff = a->plan.align[subs[0]->id];
  EXPECT_EQ(diff.form, Form::Wide);
  EXPECT_EQ(diff.ops[0].exp, exp_of(*a, subs[0]->args[0])); // each at its own price, in 64 bits
  EXPECT_EQ(diff.ops[1].exp, exp_of(*a, subs[0]->args[1]));
  EXPECT_LT(diff.ops[0].bits, 0); // a left shift: nothing lost
  EXPECT_EQ(diff.ops[0].lost, 0);
}

TEST(Align, AnAddendsLostBitsAndAVanishingAddend) {
  auto a = fxtest::analyse(R"(
FX_KERNEL double f(double big FX_RANGE(-1000, 1000), double small FX_RANGE(-1e-3, 1e-3),
                   double tiny FX_RANGE(-1e-9, 1e-9)) {
  return (big + small + 1.0) + tiny;
}
)");
  ASSERT_TRUE(a->diags.items.size() > 0);
  const auto adds = of_op(*a, Op::Add);
  ASSERT_EQ(adds.size(), 3u);
  const fx::ir::Expr *bs = with_right(adds, "small"), *c = with_right(adds, ""), *t = with_right(adds, "tiny");
  ASSERT_TRUE(bs && c && t);
  // big + small: small's price is finer by the ratio of the magnitudes
  const Align &first = a->plan.align[bs->id];
  const double expect = exp_of(*a, bs) - exp_of(*a, bs->args[1]);
  EXPECT_GT(expect, 10);
  EXPECT_EQ(first.ops[1].lost, expect);
  EXPECT_FALSE(first.ops[1].vanishes);
  EXPECT_EQ(first.ops[0].lost, 0); // big is at the sum's price or coarser
  // + 1.0: a constant the sum's price holds exactly loses nothing
  const Align &one = a->plan.align[c->id];
  EXPECT_EQ(one.ops[1].lost, 0);
  EXPECT_FALSE(one.ops[1].vanishes);
  // + tiny: all of tiny's range is below the sum's LSB (2^-21 against 1e-9)
  const Align &last = a->plan.align[t->id];
  EXPECT_TRUE(last.ops[1].vanishes);
  EXPECT_GT(last.ops[1].lost, 0);
}

TEST(Align, ProductsSquaresAndPowersOfTwo) {
  auto a = fxtest::analyse(R"(
FX_KERNEL double f(double x FX_RANGE(-3, 3), double y FX_RANGE(-0.1, 0.1)) {
  return x * y + x * x + x * 0.5 + 4.0 * y + x / 4.0 + x / (y + 2.0);
}
)");
  ASSERT_TRUE(a->ok);
  const auto muls = of_op(*a, Op::Mul), divs = of_op(*a, Op::Div);
  ASSERT_EQ(muls.size(), 4u);
  ASSERT_EQ(divs.size(), 2u);
  const Align &xy = a->plan.align[muls[0]->id];
  EXPECT_EQ(xy.form, Form::Product);
  EXPECT_EQ(xy.shift, exp_of(*a, muls[0]) - exp_of(*a, muls[0]->args[0]) - exp_of(*a, muls[0]->args[1]));
  EXPECT_EQ(xy.wide_bits, xy.shift);
  const Align &xx = a->plan.align[muls[1]->id];
  EXPECT_EQ(xx.form, Form::Square);
  EXPECT_EQ(xx.shift, exp_of(*a, muls[1]) - 2 * exp_of(*a, muls[1]->args[0]));
  const Align &half = a->plan.align[muls[2]->id];
  EXPECT_EQ(half.form, Form::Scaled);
  EXPECT_EQ(half.scaled_side, 1);
  EXPECT_EQ(half.shift, exp_of(*a, muls[2]->args[0]) - 1); // x's raw word read at 2^(ex - 1)
  const Align &four = a->plan.align[muls[3]->id];
  EXPECT_EQ(four.form, Form::Scaled);
  EXPECT_EQ(four.scaled_side, 0);
  EXPECT_EQ(four.shift, exp_of(*a, muls[3]->args[1]) + 2);
  const Align &quarter = a->plan.align[divs[0]->id];
  EXPECT_EQ(quarter.form, Form::Scaled);
  EXPECT_EQ(quarter.shift, exp_of(*a, divs[0]->args[0]) - 2);
  const Align &q = a->plan.align[divs[1]->id];
  EXPECT_EQ(q.form, Form::Quotient);
  EXPECT_EQ(q.shift, exp_of(*a, divs[1]->args[0]) - exp_of(*a, divs[1]->args[1]) - exp_of(*a, divs[1]));
  EXPECT_EQ(q.wide_bits, q.shift);
}

TEST(Align, ComparisonsAtTheFinerPriceOrWide) {
  auto a = fxtest::analyse(R"(
FX_KERNEL int f(double x FX_RANGE(0, 1e6), double y FX_RANGE(0, 1e-6), double z FX_RANGE(0, 10)) {
  int n = 0;
  if (x < y)
    n = 1;
  if (x < z)
    n = n + 2;
  return n;
}
)");
  ASSERT_TRUE(a->ok);
  const auto lts = of_op(*a, Op::Lt);
  ASSERT_EQ(lts.size(), 2u);
  const fx::ir::Expr *xy = with_right(lts, "y"), *xz = with_right(lts, "z");
  ASSERT_TRUE(xy && xz);
  const Align &far = a->plan.align[xy->id];
  EXPECT_GT(std::abs(far.ops[0].exp - far.ops[1].exp), 31);
  EXPECT_EQ(far.form, Form::CompareWide);
  const Align &near = a->plan.align[xz->id];
  EXPECT_EQ(near.form, Form::Compare);
  EXPECT_EQ(near.shift, std::min(exp_of(*a, xz->args[0]), exp_of(*a, xz->args[1])));
}

TEST(Align, AssumptionsCheckedOnTheGridPointsEnclosingTheirRange) {
  auto a = fxtest::analyse(R"(
FX_KERNEL double f(double x FX_RANGE(-3, 3), double y FX_RANGE(1, 2)) {
  return fx::range(x, -0.3, 0.3) + fx::range(x / y, -0.3, 0.3);
}
)");
  ASSERT_TRUE(a->ok);
  const auto as = of_op(*a, Op::Assume);
  ASSERT_EQ(as.size(), 2u);
  const Align &plain = a->plan.align[as[0]->id];
  EXPECT_EQ(plain.form, Form::Assume);
  const double p = std::ldexp(1.0, plain.check_exp);
  EXPECT_EQ(plain.lo_raw, static_cast<long long>(std::floor(-0.3 / p)));
  EXPECT_EQ(plain.hi_raw, static_cast<long long>(std::ceil(0.3 / p)));
  const Align &wide = a->plan.align[as[1]->id];
  EXPECT_EQ(wide.form, Form::AssumeWide); // checked on the quotient's 64-bit value
  const fx::ir::Expr *q = as[1]->args[0];
  EXPECT_EQ(wide.shift, exp_of(*a, q->args[0]) - exp_of(*a, q->args[1]) - exp_of(*a, q));
}

TEST(Align, ConversionsScaleDefines) {
  // a dictated price that is not a power of two: raw · m · 2^-s, m in [2^29, 2^30)
  for (double ratio : {3.0 / 7.0, 1.0 / 206264.8, 12345.678, 0.75}) {
    const fx::scale::Ratio q = fx::scale::ratio(ratio, 1.0);
    EXPECT_GE(q.m, 1LL << 29) << ratio;
    EXPECT_LE(q.m, 1LL << 30) << ratio;
    EXPECT_NEAR(std::ldexp(static_cast<double>(q.m), -q.s) / ratio, 1.0, 2e-9) << ratio;
  }
  EXPECT_EQ(fx::scale::quantise(0.3, 0.25), 1);
  EXPECT_EQ(fx::scale::quantise(-0.38, 0.25), -2);
  EXPECT_EQ(fx::scale::raw_inside(0.3, 0.7, 0.25), std::make_pair(2LL, 2LL));
  EXPECT_EQ(fx::scale::raw_enclosing(0.3, 0.7, 0.25), std::make_pair(1LL, 3LL));
  EXPECT_EQ(fx::scale::raw_enclosing(-1e30, 1e30, 1.0), std::make_pair(-2147483648LL, 2147483647LL));
  EXPECT_EQ(fx::scale::shift_bits(0.25, 2.0), 3.0);
  EXPECT_EQ(fx::scale::shift_bits(0, 2.0), 0.0);
}

} // namespace
