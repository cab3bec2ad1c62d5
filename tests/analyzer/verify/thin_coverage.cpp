// A kernel whose fx::range rules out most of its input box is compared on few trials: under a
// tenth of them, verify fails (exit 1), naming the kernel and the count, where it used to say
// "clean" after a remark on thin evidence (a newcomer's y = fx::range(x * 3, -1, 1) with x in
// [-10, 10] passed on 78 of 2000 trials, while the flight code saturated y). A kernel compared on
// most trials is not named, and passes alone.
// RUN: %exitcode %fxscale verify %s --trials=400 -- 2>&1 | FileCheck %s
// CHECK: | `narrow` | 400 |
// CHECK: verify: FAILED (narrow: compared on {{[1-9][0-9]?}} of 400 trials, the rest rejected (an fx::range or fx::assume false on most of the annotated inputs: narrow the annotations, or draw inputs that keep it with FX_DRAW)
// CHECK-NOT: wide:
// CHECK: exit: 1
// RUN: %exitcode %fxscale verify %s --kernels=wide --trials=400 -- 2>&1 | FileCheck %s --check-prefix=WIDE
// WIDE: verify: clean ({{[0-9]+}} trials rejected: their inputs break an fx::range or fx::assume)
// WIDE: exit: 0
#include "fx/annotate.h"

// the assumption holds on 4 % of the box
FX_KERNEL double narrow(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * fx::range(x, -0.04, 0.04); }
FX_KERNEL double wide(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * fx::range(x, -0.9, 0.9); }
