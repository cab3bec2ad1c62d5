// verify_test.cpp: verify's judgement of one compared value (verify::judge), the part of
// verify that decides whether the emitted code is wrong.
#include "verify/Verify.h"

#include <gtest/gtest.h>

namespace {

fx::ranges::ValueRange value(double lo, double hi, double err) {
  fx::ranges::ValueRange v;
  v.name = "k::y";
  v.range = fx::ranges::Interval(lo, hi);
  v.seen = true;
  v.err = err;
  return v;
}

TEST(VerifyJudge, AnErrorJustAboveTheBoundIsCounted) {
  const auto v = value(-1, 1, 1e-3);
  fx::verify::KernelReport kr;
  fx::verify::judge(kr, v, 1.0 / 1024, {0.5 + 0.9e-3, 0.5, 0.5, 0.5});
  EXPECT_EQ(kr.above_bound, 0);
  fx::verify::judge(kr, v, 1.0 / 1024, {0.5 + 1.1e-3, 0.5, 0.5, 0.5});
  EXPECT_EQ(kr.above_bound, 1);
  EXPECT_EQ(kr.compared, 2);
  EXPECT_NEAR(kr.worst_ratio, 1.1, 1e-9);
  EXPECT_EQ(kr.worst_ratio_cell, "k::y");
  EXPECT_NEAR(kr.worst_lsb, 1.1e-3 * 1024, 1e-9);
  EXPECT_EQ(kr.outside_range, 0);
}

TEST(VerifyJudge, ValuesOutsideTheirStaticRangeAreCounted) {
  auto v = value(0, 1, 1e-2);
  fx::verify::KernelReport kr;
  fx::verify::judge(kr, v, 1.0, {1.001, 1.001, 1.001, 1.001}); // the exact value outside
  EXPECT_EQ(kr.outside_range, 1);
  fx::verify::judge(kr, v, 1.0, {1.0 + 1e-6, 1.0, 1.0, 1.0}); // the fixed one outside, no fixed hull
  EXPECT_EQ(kr.outside_range, 2);
  v.has_fixed = true;
  v.fixed = fx::ranges::Interval(0, 1.0 + 1e-5); // the fixed hull the roundoff pass proved
  fx::verify::judge(kr, v, 1.0, {1.0 + 1e-6, 1.0, 1.0, 1.0});
  EXPECT_EQ(kr.outside_range, 2);
  v.assumed = true; // an assumed range is not checked
  fx::verify::judge(kr, v, 1.0, {3.0, 3.0, 3.0, 3.0});
  EXPECT_EQ(kr.outside_range, 2);
}

TEST(VerifyJudge, TheOriginalAgainstTheIrIsExactBeyondLibmsLastBits) {
  const auto v = value(-10, 10, 1.0);
  fx::verify::KernelReport kr;
  fx::verify::judge(kr, v, 1.0, {2.0, 2.0, 2.0, 2.0 * (1 + 1e-15)});
  EXPECT_EQ(kr.lowering_mismatch, 0);
  fx::verify::judge(kr, v, 1.0, {2.0, 2.0, 2.0, 2.0 + 1e-9}); // one dropped small term
  EXPECT_EQ(kr.lowering_mismatch, 1);
  EXPECT_NEAR(kr.worst_lowering, 1e-9, 1e-12);
}

TEST(VerifyJudge, CellsNoKernelTouchesAreNotCompared) {
  auto v = value(-1, 1, 0);
  v.seen = false;
  fx::verify::KernelReport kr;
  fx::verify::judge(kr, v, 1.0, {5.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(kr.compared, 0);
  EXPECT_EQ(kr.above_bound, 0);
}

} // namespace
