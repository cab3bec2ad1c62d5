// fx::assume in verify: the reference run checks each relation on the float values, so a
// trial whose drawn inputs break one is rejected (counted) and the emitted code is compared
// on the rest; through an FX_DRAW that makes the inputs satisfy it, none is rejected. The
// emitted code computes nothing for a relation (a comment at its line).
// RUN: %exitcode %fxscale verify %s --trials=400 -- 2>&1 | FileCheck %s
// RUN: sed -e 's/^FX_DRAW(gain) //' %s > %t.cpp
// RUN: %exitcode %fxscale verify %t.cpp --trials=400 -- -I%fx_include 2>&1 | FileCheck --check-prefix=NODRAW %s
// RUN: rm -rf %t.out && %fxscale emit %s -o %t.out -- && FileCheck --check-prefix=EMIT --input-file=%t.out/relation_fx.c %s
#include "fx/annotate.h"
#include <cmath>

// s = (S phi)_i and p = |phi|^2 with S S^T <= I: s^2 <= p, so |s / (p + 1)| <= 1/2.
FX_KERNEL double gain(double s FX_RANGE(-100, 100), double p FX_RANGE(0, 10000)) {
  fx::assume(s * s <= p);
  return fx::range(s / (p + 1.0), -0.5, 0.5);
}
// EMIT: /* {{.*}}relation.cpp:14 */ /* fx::assume: a relation the analysis relies on; not computed here */

// verify: s scaled into [-sqrt(p), sqrt(p)]
FX_DRAW(gain) void inside(double &s, double &p) { s = s / 100.0 * std::sqrt(p); }
// CHECK: | `gain` | 400 | 400 | 0 |
// CHECK: `gain`: inputs drawn through `inside` (FX_DRAW); 0 trials rejected
// CHECK: verify: clean
// CHECK: exit: 0
// NODRAW: | `gain` | 400 | {{[0-9]+}} | 0 |
// NODRAW: verify: clean ({{[1-9][0-9]*}} trials rejected: their inputs break an fx::range or fx::assume)
// NODRAW: exit: 0
