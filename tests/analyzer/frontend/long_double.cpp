// long double has no fixed-point representation yet (no double words): an input error at
// the declaration, not a silent int32_t.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error:
#include "fx/annotate.h"

FX_KERNEL long double q(long double x FX_RANGE(-1, 1)) { return x * 0.5L; }
// CHECK: long_double.cpp:[[@LINE-1]]:23: error: 'long double' (fxscale has no double-word representation yet) is outside the subset fxscale supports [fx-unsupported]
// CHECK: exit: 2
