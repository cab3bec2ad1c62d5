// The same kernel defined in two files (with different ranges): which one the target uses
// is unknown, so it is an input error at the second definition, naming the first (the first
// used to win silently).
// RUN: %exitcode %fxscale analyze %s %inputs/duplicate_kernel_other.cpp -- 2>&1 | FileCheck %s --implicit-check-not=error:
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1, 1)) { return x * 0.5; }
// CHECK: duplicate_kernel_other.cpp:4:18: error: 'k' is defined a second time; the other definition is at {{.*}}duplicate_kernel.cpp:[[@LINE-1]]:18 (fxscale cannot tell which one the target uses) [fx-unsupported]
// CHECK: exit: 2
