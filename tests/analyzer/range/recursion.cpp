// Recursion is outside the subset: the analysis stops at the recursive call (exit 2).
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

double halve(double v, int d) {
  if (d > 0)
    return halve(v * 0.5, d - 1);
  // CHECK: recursion.cpp:[[@LINE-1]]:12: error: recursive call of 'halve' is outside the subset fxscale supports [fx-unsupported]
  return v;
}
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return halve(x, 3); }
// CHECK: exit: 2
