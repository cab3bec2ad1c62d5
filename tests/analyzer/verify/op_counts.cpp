// verify runs the emitted code built with FX_COUNT_OPS and holds each call's runtime calls
// against the bounds `fxscale cost` derives from the emitted text: a branch-free kernel
// must match exactly, one with a data-dependent branch must fall inside its bounds.
// RUN: %exitcode %fxscale verify %s --trials 300 -- 2>&1 | FileCheck %s
// CHECK: operation counts: the runtime calls of 600 calls (instrumented build) against fxscale cost: all within its bounds (300 of them of branch-free kernels, checked for equality)
// CHECK: verify: clean
// CHECK: exit: 0
// RUN: %exitcode %fxscale verify %s --trials 50 --format json -- 2>&1 | FileCheck %s --check-prefix=JSON
// JSON: "name": "dot4"
// JSON: "op_counts_checked": 50,
// JSON-NEXT: "op_counts_outside_cost": 0,
#include "fx/annotate.h"
struct V4 {
  double x[4] FX_RANGE(-1, 1);
};
FX_KERNEL double dot4(const V4 &a, const V4 &b) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i)
    s += a.x[i] * b.x[i];
  return s;
}
FX_KERNEL double clip_gain(double u FX_RANGE(-2, 2), double g FX_RANGE(0, 3)) {
  double y = u * g;
  if (y > 1.0)
    y = 1.0 + 0.25 * (y - 1.0);
  return y;
}
