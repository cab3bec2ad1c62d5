// A comparison of values at different prices is emitted exactly: the coarser operand is
// brought to the finer operand's price (a left shift in 64 bits), never the finer one
// rounded to the coarser price, which would call x = 0.3000001 and y = 0.3 equal. (Prices
// more than 31 bits apart use fx_cmp_at: tests/analyzer/fuzz/compare_far_prices.cpp.)
// RUN: rm -rf %t && %fxscale emit %s -o %t -- && FileCheck %s < %t/compare_exact_fx.c
#include "fx/annotate.h"

FX_KERNEL double above(double x FX_RANGE(0.0, 1.0), double y FX_RANGE(0.0, 1000.0)) {
  return x > y ? 1.0 : 0.0;
}
FX_KERNEL double below(double y FX_RANGE(0.0, 1000.0), double x FX_RANGE(0.0, 1.0)) {
  return y < x ? 1.0 : 0.0;
}
// x is at 2^-31, y at 2^-22: y is shifted left by 9 bits, x is not shifted.
// CHECK: int32_t above(
// CHECK: return ((fx_scale64(x, 0) > fx_scale64(y, -9)) ?
// CHECK: int32_t below(
// CHECK: return ((fx_scale64(y, -9) < fx_scale64(x, 0)) ?
