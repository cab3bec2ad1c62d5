// Reduced from a random program (fxfuzz seed 2000404): in exact arithmetic t >= 0.003 and
// the arm `y` is never taken, but at t's price 2^-1 the fixed t of x = 0 is 0 and the
// fixed code takes it. The analysis knew (the branch flips, the bound covers the jump),
// yet the arm had no price and was emitted as `0 /* never evaluated */` (an if-arm as
// `/* never executed */`): the fixed result was 0 instead of y. Arms only the fixed code
// reaches are now priced and emitted from the roundoff pass's values.
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
// RUN: rm -rf %t && %fxscale emit %s -o %t -- && FileCheck --check-prefix=EMIT %s < %t/flip_into_unreached_arm_fx.c
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double pick(double x FX_RANGE(0, 1000), double y FX_RANGE(1e-4, 5e-4)) {
  double t = x * 1.0e6 + 0.003;
  return t <= 1e-4 ? y : 2.0;
}
FX_KERNEL double pick_if(double x FX_RANGE(0, 1000), double y FX_RANGE(1e-4, 5e-4)) {
  double t = x * 1.0e6 + 0.003;
  double r = 2.0;
  if (t <= 1e-4) {
    double w = y * 3.0;
    r = w;
  }
  return r;
}
// CHECK: | `pick` | 300 | 300 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 |
// CHECK: | `pick_if` | 300 | 300 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 |
// CHECK: verify: clean
// CHECK: exit: 0
// EMIT-NOT: never
// EMIT: int32_t pick(
// EMIT: ? fx_rescale(y, -{{[0-9]+}}, -{{[0-9]+}}) :
// EMIT: int32_t pick_if(
// EMIT: w = fx_mul(y,
// EMIT: r = fx_rescale(w,
