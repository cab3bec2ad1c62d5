// fxscale emit refuses to write code when the analysis has error-level findings, says
// which, exits 1 and leaves no directory behind.
// RUN: rm -rf %t.dir
// RUN: %exitcode %fxscale emit %s -o %t.dir -- 2>&1 | FileCheck %s
// RUN: not test -e %t.dir
// RUN: %exitcode %fxscale emit %s -- 2>&1 | FileCheck %s --check-prefix=NODIR
// NODIR: emit needs -o DIR
// NODIR: exit: 2
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return 1.0 / x; }
// CHECK: refuse.cpp:[[@LINE-1]]:18: error: 'k::return' has no finite range: no price is safe [fx-overflow]
// CHECK: refuse.cpp:[[@LINE-2]]:63: error: divisor range [-1, 1] contains zero [fx-domain]
// CHECK: fxscale: emit refuses to write code: the analysis has 2 error-level finding(s), listed above
// CHECK: exit: 1
