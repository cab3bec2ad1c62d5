// A by-value parameter the kernel assigns keeps its FX_RANGE: the caller passes any value
// inside it on every call, whatever the kernel stores into its copy. Before the fix the
// parameter was refined like state, to the hull of its stores: `x = fmin(fmax(x, -1), 1)`
// narrowed x to [-1, 1], raw was priced for [-2, 2] and return for [-3, 3], the emitted
// code saturated x = 10 to 1 (21 in float, 4 in fixed point), and verify, drawing inside the
// narrowed range, was clean (exit 0 throughout). Found by a newcomer's trial.
// RUN: %fxscale analyze %s --format table -- | FileCheck %s
// CHECK: | `clamp_after::raw` | [-20, 20] |
// CHECK: | `clamp_after::return` | [-21, 21] |
// CHECK: | `clamp_after::x` | [-10, 10] |
// CHECK: | `rescaled::return` | [-1000.0010000000001, 1000.0010000000001] |
// CHECK: | `rescaled::x` | [-1, 1] |
// RUN: %exitcode %fxscale verify %s --trials 300 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean
// VERIFY: exit: 0
// The edge of the annotation, replayed: it was refused as outside the range the analysis
// covered ([-1, 1]).
// RUN: rm -rf %t && mkdir -p %t
// RUN: printf 'kernel,clamp_after::x\nclamp_after,10\nclamp_after,-10\n' > %t/edge.csv
// RUN: %exitcode %fxscale verify %s --kernels=clamp_after --inputs %t/edge.csv -- 2>&1 | FileCheck %s --check-prefix=EDGE
// EDGE: | `clamp_after` | 2 | 2 | 0 |
// EDGE: verify: clean
// EDGE: exit: 0
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double clamp_after(double x FX_RANGE(-10, 10)) {
  double raw = x * 2.0;
  x = std::fmin(std::fmax(x, -1.0), 1.0);
  return raw + x;
}

// the store is a thousandth of the input; the sum needs the input's range
FX_KERNEL double rescaled(double x FX_RANGE(-1, 1)) {
  double y = x * 1000;
  x = x * 0.001;
  return y + x;
}
