// A kernel may call a function defined in another analysed file; a call to a function
// defined nowhere is an error at the call.
// RUN: %fxscale analyze %s %inputs/cross_tu_helper.cpp --format=table -- | FileCheck %s
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --check-prefix=ALONE
#include "fx/annotate.h"

double scaled(double x);

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return scaled(x); }
// CHECK: | `scaled::return` | [-0.25, 0.25] | proven | 2^-32 | Q-1.32 |
// ALONE: cross_tu.cpp:[[@LINE-2]]:59: error: call to 'scaled', which has no definition in the analysed files [fx-unsupported]
// ALONE: exit: 2
