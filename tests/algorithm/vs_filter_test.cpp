// vs_filter_test.cpp: the VS estimators on the truth simulation: the zero-error case stays
// within its method error, the filter converges on a fixed seed, and the dense and split
// estimators agree to rounding.
#include <algorithm>
#include <cstdio>
#include "paper.h"
#include "sim.h"
#include "vs.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using vssim::Case;
using vssim::Estimator;

const vssim::Truth &truth() {
  static const vssim::Truth t = vssim::make_truth(vssim::Trajectory(600.0));
  return t;
}

vssim::SimOptions options(Case c, Estimator e, bool noise = false) {
  vssim::SimOptions o;
  o.error_case = c;
  o.estimator = e;
  o.noise = noise;
  o.seed = 42;
  o.progress = false;
  return o;
}

// With all errors zero, what the estimates pick up is the method error of the path rule
// and of the linearisation: the issue's bounds are 0.01" (alpha, beta), 1e-5 % (delta),
// 1e-5 "/s (eps).
TEST(Filter, ZeroErrorCaseStaysWithinMethodError) {
  for (Estimator e : {Estimator::Dense, Estimator::Split})
    for (int run = 0; run < 3; ++run) {
      const vssim::RunResult r = vssim::run_one(truth(), options(Case::Zero, e), run);
      for (int k = 0; k < vs::kGyros; ++k) {
        EXPECT_LT(std::fabs(r.estimate.alpha[k]) / vs::kArcsec, 0.01);
        EXPECT_LT(std::fabs(r.estimate.beta[k]) / vs::kArcsec, 0.01);
        EXPECT_LT(std::fabs(r.estimate.delta[k]) * 100.0, 1e-5);
        EXPECT_LT(std::fabs(r.estimate.eps[k]) / vs::kArcsec, 1e-5);
      }
    }
}

// 60' errors (up to a degree and more) are estimated from zero to a few hundredths of an
// arcsecond: the prior error shrinks by more than 10^4 for the misalignments, and the
// filter's own sigma shrinks with it.
TEST(Filter, ConvergesOnFixedSeed) {
  const vssim::RunResult r = vssim::run_one(truth(), options(Case::Arcmin60, Estimator::Split), 0);
  EXPECT_EQ(r.cycles, 624);
  for (int k = 0; k < vs::kGyros; ++k) {
    EXPECT_GT(std::fabs(r.truth.alpha[k]) + std::fabs(r.truth.beta[k]), 1e-4); // really drawn
    EXPECT_LT(std::fabs(r.truth.alpha[k] - r.estimate.alpha[k]) / vs::kArcsec, 0.1);
    EXPECT_LT(std::fabs(r.truth.beta[k] - r.estimate.beta[k]) / vs::kArcsec, 0.1);
    EXPECT_LT(std::fabs(r.truth.delta[k] - r.estimate.delta[k]) * 100.0, 1e-4);
    EXPECT_LT(r.sigma_ratio[k], 1e-3);
    EXPECT_LT(r.sigma_ratio[4 + k], 1e-3);
    EXPECT_LT(r.sigma_ratio[8 + k], 1e-2);
  }
}

// With sensor noise the estimates still land well inside the prior.
TEST(Filter, ConvergesWithNoise) {
  const vssim::RunResult r =
      vssim::run_one(truth(), options(Case::Arcmin20, Estimator::Split, true), 1);
  for (int k = 0; k < vs::kGyros; ++k) {
    EXPECT_LT(std::fabs(r.truth.alpha[k] - r.estimate.alpha[k]) / vs::kArcsec, 30.0);
    EXPECT_LT(std::fabs(r.truth.beta[k] - r.estimate.beta[k]) / vs::kArcsec, 30.0);
  }
}

// The two estimators are the same mathematics (block-diagonal H, diagonal P0 and R): on
// the same run their estimates differ by rounding only, far below the estimation error.
// One condition is the exception: 60' without noise, where R (1e-18 rad^2, conditioning
// only) against P0 ((20')^2) leaves the dense covariance update about 3 of its 16 digits.
// With one update per cycle (no re-linearisation pulling both onto one fixed point) the
// dense form's rounding then moves its estimate by a part of the estimation error itself
// (this run: up to 0.27 of it, in beta); the split form's square root keeps its digits.
// Held there to half the larger of the two estimation errors; the 100-run statistic of
// that cell differs too (algorithm/README.md).
TEST(Filter, DenseAndSplitAgreeToRounding) {
  double worst = 0;
  for (Case c : {Case::Arcmin20, Case::Arcmin60})
    for (bool noise : {false, true}) {
      const vssim::RunResult d = vssim::run_one(truth(), options(c, Estimator::Dense, noise), 2);
      const vssim::RunResult s = vssim::run_one(truth(), options(c, Estimator::Split, noise), 2);
      const bool ill = c == Case::Arcmin60 && !noise;
      auto check = [&](double dv, double sv, double truth_v, double rounding) {
        const double err = std::max(std::fabs(truth_v - dv), std::fabs(truth_v - sv));
        if (ill)
          worst = std::max(worst, std::fabs(dv - sv) / err);
        EXPECT_NEAR(dv, sv, ill ? 0.5 * err + rounding : rounding);
      };
      for (int k = 0; k < vs::kGyros; ++k) {
        check(d.estimate.alpha[k], s.estimate.alpha[k], s.truth.alpha[k], 1e-12);
        check(d.estimate.beta[k], s.estimate.beta[k], s.truth.beta[k], 1e-12);
        check(d.estimate.delta[k], s.estimate.delta[k], s.truth.delta[k], 1e-14);
        check(d.estimate.eps[k], s.estimate.eps[k], s.truth.eps[k], 1e-16);
      }
      for (int i = 0; i < vs::kParams; ++i)
        EXPECT_NEAR(d.sigma_ratio[i], s.sigma_ratio[i], (ill ? 1e-3 : 1e-6) * d.sigma_ratio[i]) << i;
    }
  std::printf("  60' without noise: dense and split differ by up to %.3f of the estimation error\n", worst);
}

// The Table 2 figures of a short seeded run (30 runs, seed 1, 600 s, split), held within
// 15 % of what this code gives: a regression guard for the numbers reports/table2.md
// prints (100 runs). A deliberate change of the filter updates the values here, with the
// reason in its commit. The noise-free 20' and 60' cells must also stay at or below the
// paper's (its Table 2). The noise-free 60' alpha cell is heavy-tailed with one update per
// cycle (100 runs: 0.04" to 0.17" over seeds 1, 2, 3, 7; algorithm/README.md): the value
// here is this seed's.
TEST(Table2, ShortSeededRunHoldsItsFigures) {
  struct Row {
    Case c;
    bool noise;
    vssim::GroupStat want;
  };
  const Row rows[] = {
      {Case::Zero, false, {0.0005261, 0.0004375, 2.791e-07, 1.089e-06}},
      {Case::Zero, true, {6.26, 6.467, 0.002929, 0.00272}},
      {Case::Arcmin20, false, {0.002577, 0.003208, 1.804e-06, 2.414e-05}},
      {Case::Arcmin20, true, {6.289, 6.447, 0.002977, 0.008826}},
      {Case::Arcmin60, false, {0.0207, 0.02925, 1.428e-05, 0.0002132}},
      {Case::Arcmin60, true, {6.326, 6.5, 0.002984, 0.008821}},
  };
  for (const Row &row : rows) {
    vssim::SimOptions o = options(row.c, Estimator::Split, row.noise);
    o.seed = 1;
    o.runs = 30;
    const vssim::GroupStat g = vssim::monte_carlo(truth(), o).stat;
    const double got[4] = {g.alpha_arcsec, g.beta_arcsec, g.delta_percent, g.eps_arcsec_per_s};
    const double want[4] = {row.want.alpha_arcsec, row.want.beta_arcsec, row.want.delta_percent,
                            row.want.eps_arcsec_per_s};
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(got[i], want[i], 0.15 * want[i]) << "case " << static_cast<int>(row.c) << " noise " << row.noise
                                                   << " group " << i;
    if (!row.noise && row.c != Case::Zero) {
      const vssim::GroupStat p = vssim::paper_table2(row.c);
      EXPECT_LE(g.alpha_arcsec, p.alpha_arcsec);
      EXPECT_LE(g.beta_arcsec, p.beta_arcsec);
      EXPECT_LE(g.delta_percent, p.delta_percent);
      EXPECT_LE(g.eps_arcsec_per_s, p.eps_arcsec_per_s);
    }
  }
}

// With one quantiser phase for every run, the GSP quantisation is one realisation shared by
// all runs: a mean error of the gyro that sets the statistic, here more than half its σ in α
// or β (30 runs: α m = -1.39", σ = 1.82"; the tapered window has made it smaller than it
// was, 5.8" against 1.7"). With the phase drawn per run (the default) that mean is gone
// (below a quarter of σ), and the filter's own σ matches its actual error to within a factor
// of two in every group (NEES near 1).
TEST(MonteCarlo, RandomQuantiserPhaseRemovesTheSharedMeanError) {
  vssim::SimOptions o = options(Case::Arcmin20, Estimator::Split, true);
  o.seed = 1;
  o.runs = 30;
  auto mean_share = [](const vssim::GroupDetail &d) {
    return std::max(std::fabs(d.m[0]) / d.s[0], std::fabs(d.m[1]) / d.s[1]);
  };
  o.random_phase = false;
  const vssim::GroupDetail one = vssim::monte_carlo(truth(), o).detail;
  EXPECT_GT(mean_share(one), 0.5);
  o.random_phase = true;
  const vssim::GroupDetail drawn = vssim::monte_carlo(truth(), o).detail;
  EXPECT_LT(mean_share(drawn), 0.25);
  for (int g = 0; g < 4; ++g) {
    EXPECT_GT(drawn.nees[g], 0.5) << g;
    EXPECT_LT(drawn.nees[g], 2.0) << g;
  }
}

// Results depend on (seed, run) only, not on the number of threads.
TEST(MonteCarlo, ThreadCountDoesNotChangeResults) {
  vssim::SimOptions o = options(Case::Arcmin20, Estimator::Split, true);
  o.runs = 6;
  o.threads = 1;
  const vssim::MonteCarloResult a = vssim::monte_carlo(truth(), o);
  o.threads = 2;
  const vssim::MonteCarloResult b = vssim::monte_carlo(truth(), o);
  EXPECT_EQ(a.stat.alpha_arcsec, b.stat.alpha_arcsec);
  EXPECT_EQ(a.stat.eps_arcsec_per_s, b.stat.eps_arcsec_per_s);
}

} // namespace
