// Constant-trip loops are analysed exactly (unrolled): each array element has its own
// range, and an accumulator over a loop gets the exact sum of its addends' ranges.
// RUN: %fxscale analyze --format=table %s -- | FileCheck %s
#include "fx/annotate.h"

struct T {
  double w[4] FX_RANGE(-8.0, 8.0);
};

FX_KERNEL double k(T &t, double x FX_RANGE(0.0, 1.0)) {
  double acc = 0.0;
  for (int i = 0; i < 4; ++i) {
    t.w[i] = x * (i + 1); // element i in [0, i + 1]
    acc += t.w[i];
  }
  return acc; // [0, 10]
}
// CHECK: | `T::w[0]` | [0, 1] | proven | 2^-30 |
// CHECK: | `T::w[1]` | [0, 2] | proven | 2^-29 |
// CHECK: | `T::w[2]` | [0, 3] | proven | 2^-29 |
// CHECK: | `T::w[3]` | [0, 4] | proven | 2^-28 |
// CHECK: | `k::acc` | [0, 10] | proven | 2^-27 |
// CHECK: | `k::return` | [0, 10] | proven | 2^-27 |
