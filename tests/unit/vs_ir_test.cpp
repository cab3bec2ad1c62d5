// vs_ir_test.cpp: the VS algorithm as fxscale lowers it is the algorithm the compiler
// builds: running the analysed IR in the reference interpreter (float) through a
// simulated flight gives the compiled code's estimates, for both estimators. A lowering
// bug (a wrong operator, a lost statement, a stale table) shows here.
#include "vs_fx.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const vssim::Truth &short_truth() {
  static const vssim::Truth t = vssim::make_truth(vssim::Trajectory(120.0));
  return t;
}

void compare(vssim::Estimator e, bool noise) {
  auto a = vsfx::analyse_vs(e);
  ASSERT_EQ(a->status, fx::driver::Status::Ok) << a->error;
  vssim::SimOptions o;
  o.error_case = vssim::Case::Arcmin20;
  o.noise = noise;
  o.estimator = e;
  vsfx::Observations obs;
  vssim::RunResult ir;
  {
    vsfx::IrImpl impl(*a, e, fx::exec::Mode::Float, &obs);
    ir = vssim::run_one(short_truth(), o, 3, impl);
  }
  const vssim::RunResult compiled = vssim::run_one(short_truth(), o, 3);
  EXPECT_EQ(ir.cycles, compiled.cycles);
  for (int k = 0; k < vs::kGyros; ++k) {
    EXPECT_EQ(ir.estimate.alpha[k], compiled.estimate.alpha[k]);
    EXPECT_EQ(ir.estimate.beta[k], compiled.estimate.beta[k]);
    EXPECT_EQ(ir.estimate.delta[k], compiled.estimate.delta[k]);
    EXPECT_EQ(ir.estimate.eps[k], compiled.estimate.eps[k]);
  }
  // the estimates moved: the comparison is not of two zero vectors
  EXPECT_GT(std::fabs(compiled.estimate.alpha[0]), 1e-5);
  EXPECT_GT(obs.ops, 1000000u);
}

TEST(VsIr, SplitFloatRunMatchesCompiled) { compare(vssim::Estimator::Split, true); }
TEST(VsIr, DenseFloatRunMatchesCompiled) { compare(vssim::Estimator::Dense, false); }

} // namespace
