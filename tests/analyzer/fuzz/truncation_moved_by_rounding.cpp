// Reduced from a random program (fxfuzz, seed 1000113, once its generator truncated reals to
// integers): (int)(x * c) of a rounded x is another integer in fixed point wherever x * c is
// near an integer boundary, and the analysis gave the truncation no error at all (verify: 38
// of 300 results above their bound, by up to 2.7e7 times, exit 0 for analyze and emit). The
// truncation's bound is now floor(e) + 1 of its operand's bound e (0 where every value the
// fixed and the exact operand can take truncates to one integer), and integer arithmetic,
// comparisons, selects and conversions back to real carry it.
// RUN: %fxscale analyze --format=table %s -- 2>&1 | FileCheck --check-prefix=RANGE %s
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

FX_KERNEL double trunc_step(double x FX_RANGE(-2.0, 2.0) FX_PRICE(0.0625), double y FX_RANGE(0.0, 0.99)) {
  const double steps = (double)(int)(x * 8.55870526667336);
  const double tenths = (double)(int)(y * 10.0);
  return steps * 0.5 + tenths;
}
// RANGE: | `trunc_step::return` | [-8.5, 17.5] | proven | 2^-26 | Q5.26 | 0 | 1.50000001{{[0-9]*}} |
// RANGE: | `trunc_step::steps` | [-17, 17] | proven | 2^-26 | Q5.26 | 0 | 1 |
// RANGE: | `trunc_step::tenths` | [0, 9] | proven | 2^-27 | Q4.27 | 0 | 1 |
// CHECK: | `trunc_step` | 300 | 300 | 0 |
// CHECK: verify: clean
// CHECK: exit: 0
