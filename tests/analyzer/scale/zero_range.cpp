// A value whose exact range is [0, 0] carries a fixed-point error of a few LSB of its own
// price; those LSB no longer choose a finer price each round (the price rounds never
// settled, and sqrt of [0, 0] was refused with fx-overflow). Analysed, emitted, verified.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error: --implicit-check-not=warning:
// RUN: %exitcode %fxscale verify %s --trials=50 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double root(double x FX_RANGE(0, 0)) { return sqrt(x); }
FX_KERNEL double trig(double x FX_RANGE(0, 0)) { return sin(x) + x * x; }
// CHECK: exit: 0
// VERIFY: verify: clean
// VERIFY: exit: 0
