// vs_filter_test.cpp: the VS estimators on the truth simulation: the zero-error case stays
// within its method error, the filter converges on a fixed seed, and the dense and split
// estimators agree to rounding.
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
TEST(Filter, DenseAndSplitAgreeToRounding) {
  for (Case c : {Case::Arcmin20, Case::Arcmin60})
    for (bool noise : {false, true}) {
      const vssim::RunResult d = vssim::run_one(truth(), options(c, Estimator::Dense, noise), 2);
      const vssim::RunResult s = vssim::run_one(truth(), options(c, Estimator::Split, noise), 2);
      for (int k = 0; k < vs::kGyros; ++k) {
        EXPECT_NEAR(d.estimate.alpha[k], s.estimate.alpha[k], 1e-12);
        EXPECT_NEAR(d.estimate.beta[k], s.estimate.beta[k], 1e-12);
        EXPECT_NEAR(d.estimate.delta[k], s.estimate.delta[k], 1e-14);
        EXPECT_NEAR(d.estimate.eps[k], s.estimate.eps[k], 1e-16);
      }
      for (int i = 0; i < vs::kParams; ++i)
        EXPECT_NEAR(d.sigma_ratio[i], s.sigma_ratio[i], 1e-6 * d.sigma_ratio[i]) << i;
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
