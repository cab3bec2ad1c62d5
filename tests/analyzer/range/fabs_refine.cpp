// A branch on fabs(x) below a bound refines x in its arm to between the bound's negation and
// the bound, as x < c refines x (before, fabs was not followed: y's range was [-2, 2]). Its
// error bound keeps the jump at |x| = 1, where the arms give -0.5 and 0.5 and the two codes
// may decide the branch differently: 1, a true bound. In the roundoff pass the refinement is
// relaxed by x's error bound, as every flipping branch's is (Interp::refine).
// RUN: %fxscale analyze %s --format table -- 2>/dev/null | FileCheck %s
// CHECK: | `soft::return` | [-0.5, 0.5] | proven | 2^-31 |
// CHECK: | `soft::y` | [-0.5, 0.5] | proven | 2^-31 |
// RUN: %fxscale verify %s --trials 500 -- | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double soft(double x FX_RANGE(-4, 4)) {
  double y;
  if (fabs(x) < 1.0)
    y = x * 0.5;
  else
    y = 0.5;
  return y;
}
