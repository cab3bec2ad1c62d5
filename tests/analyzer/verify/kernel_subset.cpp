// verify --kernels selecting only the kernels of one file still builds the float original of
// every file: the selected kernel calls a function defined in the other one. (Before the
// fix the other file was left out: "undefined symbol: _Z10scaled_sumdd", exit 2.)
// RUN: %exitcode %fxscale verify %s %inputs/helper_def.cpp --kernels=^k$ --trials 200 -- 2>&1 | FileCheck %s
// CHECK-NOT: undefined symbol
// CHECK: exit: 0
#include "fx/annotate.h"
double scaled_sum(double a, double b);
FX_KERNEL double k(double u FX_RANGE(-2, 2), double v FX_RANGE(-1, 1)) { return scaled_sum(u, v) * 0.5; }
