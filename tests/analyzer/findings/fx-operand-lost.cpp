// fx-operand-lost, its whole life in one place (docs/findings/fx-operand-lost.md): an
// addend whose whole range is below the result's LSB always aligns to 0 (the plan's
// alignment, read by check/Check.cpp). A warning: exit 0, 1 under --werror; SARIF carries
// the ID; fx-allow on the line before suppresses it. Its twin, a step that loses bits but not
// all of them, is a precision loss instead.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES -implicit-check-not='{{warning|error}}:'
// FIRES: fires.cpp:3:16: warning: the right operand of '+' is lost: its range [-1e-07, 1e-07] is entirely below the result's LSB 2^-11 (0.000488), so it always aligns to 0 [fx-operand-lost]
// FIRES: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=WERROR
// WERROR: exit: 1
// RUN: %fxscale analyze --format sarif %t/fires.cpp -- | FileCheck %s --check-prefix=SARIF
// SARIF: "ruleId": "fx-operand-lost"
// RUN: %exitcode %fxscale analyze %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='[fx-operand-lost]'
// QUIET: quiet.cpp:4:16: warning: the right operand of '+' loses 26 bits to alignment (price 2^-37 -> 2^-11), adding up to 0.000244 of error [fx-precision-loss]
// QUIET: exit: 0
// fmin / fmax: an operand that can win but lies wholly below the result's LSB (a clamp to a
// bound far larger than the value) is 0 wherever it wins; its twin clamps to bounds of the
// value's own magnitude, and an operand that never wins (fmax(tiny, negative)) is quiet.
// RUN: %exitcode %fxscale analyze %t/clamp.cpp -- 2>&1 | FileCheck %s --check-prefix=CLAMP -implicit-check-not='{{warning|error}}:'
// CLAMP: clamp.cpp:3:111: warning: the left operand of 'fmax' is lost where it wins: its range [-2e-09, 2e-09] is entirely below the result's LSB 2^-21 (4.77e-07), so the result is 0 there [fx-operand-lost]
// CLAMP: clamp.cpp:3:106: note: the result's range [-2e-09, 1000] sets its price to 2^-21
// CLAMP: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED -implicit-check-not='warning:'
// ALLOWED: 1 finding suppressed in the source
// ALLOWED: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
FX_KERNEL double drift(double pos FX_RANGE(-1e6, 1e6), double step FX_RANGE(-1e-7, 1e-7)) {
  return pos + step;
}
//--- quiet.cpp
#include "fx/annotate.h"
// the step loses bits (fx-precision-loss) but not all of them
FX_KERNEL double drift(double pos FX_RANGE(-1e6, 1e6), double step FX_RANGE(-1e-2, 1e-2)) {
  return pos + step;
}
//--- clamp.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double floor_at(double v FX_RANGE(-2e-9, 2e-9), double lim FX_RANGE(-1000.0, 1000.0)) { return fmax(v, lim); }
FX_KERNEL double own_bounds(double v FX_RANGE(1e-9, 2e-9)) { return fmin(fmax(v, 1.2e-9), 1.8e-9); }
FX_KERNEL double never_wins(double v FX_RANGE(-1000.0, 1000.0)) { return fmax(1e-12, v - 2000.0); }
//--- allowed.cpp
#include "fx/annotate.h"
FX_KERNEL double drift(double pos FX_RANGE(-1e6, 1e6), double step FX_RANGE(-1e-7, 1e-7)) {
  // fx-allow(fx-operand-lost): the drift model is disabled in this configuration
  return pos + step;
}
