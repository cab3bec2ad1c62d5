// prover_test.cpp: the Z3 prover's answers are decided by resource counts (rlimit), not by
// time, so an analysis gives the same result on any machine at any load; the budget of
// all queries together stops further queries (more assumptions, never fewer).
#include "range/Sym.h"

#include <gtest/gtest.h>

using namespace fx::ranges;
using fx::ir::Op;

namespace {
// x - x·y with x, y in [0, 1]: intervals give [-1, 1]; the exact range, that of x(1 - y),
// is [0, 1]. Asking for [-0.01, 1.01] needs Z3 (the intervals' hull reaches -1).
int build(SymGraph &g) {
  const int x = g.leaf(Interval(0, 1)), y = g.leaf(Interval(0, 1));
  const int xy = g.op(Op::Mul, x, y, Interval(0, 1));
  return g.op(Op::Sub, x, xy, Interval(-1, 1));
}
} // namespace

TEST(Prover, ProvesWhatIntervalsCannot) {
  SymGraph g;
  const int r = build(g);
  Prover p{ProverLimits{}};
  EXPECT_TRUE(p.proves_within(g, r, -0.01, 1.01, 1));
  EXPECT_FALSE(p.proves_within(g, r, 0.01, 1.01, 2)); // x = 0 gives 0: not provable
  EXPECT_EQ(p.queries, 2u);
  EXPECT_GT(p.rlimit_spent, 0u);
}

TEST(Prover, TheResourceLimitDecidesNotTheClock) {
  SymGraph g;
  const int r = build(g);
  ProverLimits tiny;
  tiny.rlimit = 5; // far below what the proof needs
  Prover p(tiny);
  EXPECT_FALSE(p.proves_within(g, r, -0.01, 1.01, 1));
  EXPECT_EQ(p.proved, 0u);
  // The same query again with the same limits: the same answer (and the failed site is not
  // asked again).
  EXPECT_FALSE(p.proves_within(g, r, -0.01, 1.01, 1));
  EXPECT_EQ(p.skipped, 1u);
}

TEST(Prover, TheRunBudgetStopsLaterQueries) {
  SymGraph g;
  const int r = build(g);
  ProverLimits lim;
  lim.budget_rlimit = 1;
  Prover p(lim);
  p.proves_within(g, r, -0.01, 1.01, 1); // spends at least the one unit the budget allows
  EXPECT_FALSE(p.proves_within(g, r, -0.02, 1.02, 2));
  EXPECT_EQ(p.skipped, 1u);
}
