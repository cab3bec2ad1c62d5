// sin/cos of an argument range reaching 8 rad, beyond the runtime's exact range reduction,
// is an error at its line (it used to pass, and the emitted code overflowed); angles below
// 8 rad, and tiny ones at very fine prices, are emitted and verified.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error:
// RUN: %exitcode %fxscale verify %s --kernels='ok|tiny' --trials=300 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double wide(double x FX_RANGE(-100, 100)) { return sin(x); }
// CHECK: trig_domain.cpp:[[@LINE-1]]:62: error: sin of an argument range [-100, 100] reaching 8 rad: the runtime's exact range reduction holds below 8 rad; wrap the angle into [-pi, pi] before the call
FX_KERNEL double huge(double x FX_RANGE(0, 1e17)) { return cos(x); }
// CHECK: trig_domain.cpp:[[@LINE-1]]:60: error: cos of an argument range [0, 1e+17] reaching 8 rad
FX_KERNEL double ok(double x FX_RANGE(-7.5, 7.5)) { return sin(x) + cos(x); }
FX_KERNEL double tiny(double x FX_RANGE(-1e-9, 1e-9)) { return sin(x) * 1e6; }
// CHECK: exit: 1
// VERIFY: verify: clean
// VERIFY: exit: 0
