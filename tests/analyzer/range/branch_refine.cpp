// A comparison refines the integer it reads in each arm: in the else arm of `n < 3` n is
// at least 3 (not 4), in the then arm of `n > 7` at least 8, in its else arm at most 7.
// Each bound is reached by an input (n = 3, 8, 7), so a refinement one off gives a range
// that an input leaves (and verify sees it).
// RUN: %fxscale analyze --format=table %s -- | FileCheck %s
// RUN: %exitcode %fxscale verify %s --trials=200 -- 2>&1 | FileCheck --check-prefix=VERIFY %s
#include "fx/annotate.h"

FX_KERNEL double inv(int n FX_RANGE(0, 10), double y FX_RANGE(0.0, 1.0)) {
  double r = 0.0;
  if (n < 3)
    r = y;
  else
    r = 2.0 / (n - 2);
  double t = 0.0;
  if (n > 7)
    t = 1.0 / (n - 7);
  else
    t = 1.0 / (8 - n);
  return r + t;
}
// CHECK: | `inv::r` | [0, 2] | proven |
// CHECK: | `inv::t` | [0, 1] | proven |
// VERIFY: | `inv` | 200 | 200 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 |
// VERIFY: verify: clean
