// A kernel whose fx::range rules out most of its input box is compared on few trials: verify
// still reports what it compared, and says that the evidence is thin (under a tenth of the
// trials compared), naming the kernel and the count; a kernel compared on most trials is not
// named.
// RUN: %exitcode %fxscale verify %s --trials=400 -- 2>&1 | FileCheck %s
// CHECK: | `narrow` | 400 |
// CHECK: compared on under a tenth of their trials, the rest rejected by an fx::range {{.*}}: narrow ({{[1-9][0-9]?}} of 400)
// CHECK-NOT: wide (
// CHECK: verify: clean ({{[0-9]+}} trials rejected: their inputs break an fx::range or fx::assume)
// CHECK: exit: 0
#include "fx/annotate.h"

// the assumption holds on 4 % of the box
FX_KERNEL double narrow(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * fx::range(x, -0.04, 0.04); }
FX_KERNEL double wide(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * fx::range(x, -0.9, 0.9); }
