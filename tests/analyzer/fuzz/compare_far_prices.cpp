// Reduced from a random program (fxfuzz seed 11000026 and others): a comparison of a sine at
// 2^-56 with a sum at 2^-21 scaled the coarser operand to the finer price in 64 bits, which
// overflowed (every call) and could decide the comparison wrongly; min/max the same. Now
// an exact comparison at any two prices (fx_cmp_at).
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double cmp(double x0 FX_RANGE(-240.0, 240.0), double t FX_RANGE(-1e4, 1e4)) {
  return sin(1.22e-08 + 0.0 * x0) >= (410.9 + x0) ? -2.1e-06 : t;
}
FX_KERNEL double lo(double tiny FX_RANGE(-1e-9, 1e-9), double big FX_RANGE(-500.0, 500.0)) {
  return fmin(tiny, big) + fmax(tiny * 1e3, big * 1e-3);
}
// CHECK: | `cmp` | 300 | 300 | 0 |
// CHECK-SAME: | 0 | 0 | 0 / 0 |
// CHECK: | `lo` | 300 | 300 | 0 |
// CHECK-SAME: | 0 | 0 | 0 / 0 |
// CHECK: verify: clean
