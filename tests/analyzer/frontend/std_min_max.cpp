// std::min, std::max and std::clamp return a reference, which the subset has no value for:
// the message names the function and what to write instead (seventh newcomer's trial: it
// said "the place `std::min(x, 1.0)` (CallExpr) is outside the subset").
// RUN: %exitcode %fxscale analyze %s -- -std=c++17 2>&1 | FileCheck %s
// CHECK: std_min_max.cpp:[[@LINE+6]]:14: error: 'std::min' (it returns a reference) is outside the subset fxscale supports [fx-unsupported]
// CHECK: note: suggested fix: use fmin (std::fmin)
// CHECK: exit: 2
#include "fx/annotate.h"
#include <algorithm>
FX_KERNEL double mm(double x FX_RANGE(-5, 5)) {
  double y = std::min(x, 1.0);
  return y;
}
