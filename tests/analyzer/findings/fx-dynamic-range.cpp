// fx-dynamic-range, its whole life in one place (docs/findings/fx-dynamic-range.md): a value
// whose range excludes 0 but spans more magnitudes than one price keeps with
// --min-significant-bits (default 8) at its smallest (check/Check.cpp). A warning: exit 0,
// 1 under --werror; a lower --min-significant-bits accepts it; fx-allow on the line before
// suppresses it. Its twin, a divisor within a factor of 4, is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:2:18: warning: 'inv::return' spans [0.001, 1e+06] (29.9 bits of magnitude): at price 2^-10 its smallest values keep 1 significant bits [fx-dynamic-range]
// FIRES: fires.cpp:2:29: warning: 'inv::r' spans [1e-06, 1000] (29.9 bits of magnitude): at price 2^-21 its smallest values keep 2 significant bits [fx-dynamic-range]
// FIRES: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=WERROR
// WERROR: exit: 1
// RUN: %exitcode %fxscale analyze --werror --min-significant-bits 1 %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=LOWER -implicit-check-not='warning:'
// LOWER: exit: 0
// A value below every price fxscale uses, zero inside its range (an outsider's case: an input
// of range +-1e-300 was priced 2^-500, always 0, and nothing said so).
// RUN: %exitcode %fxscale analyze %t/tiny.cpp -- 2>&1 | FileCheck %s --check-prefix=TINY
// TINY: tiny.cpp:2:30: warning: 'damp::x' ranges over [-1e-300, 1e-300], below the finest price fxscale uses (2^-500): held at it, its largest values keep 0 significant bits (it is always 0) [fx-dynamic-range]
// TINY: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED -implicit-check-not='warning:'
// ALLOWED: 2 findings suppressed in the source
// ALLOWED: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
FX_KERNEL double inv(double r FX_RANGE(1e-6, 1e3)) { return 1.0 / r; }
//--- tiny.cpp
#include "fx/annotate.h"
FX_KERNEL double damp(double x FX_RANGE(-1e-300, 1e-300), double g FX_RANGE(0, 1)) { return g * x + 1.0; }
//--- quiet.cpp
#include "fx/annotate.h"
FX_KERNEL double inv(double r FX_RANGE(0.5, 2)) { return 1.0 / r; }
//--- allowed.cpp
#include "fx/annotate.h"
// fx-allow(fx-dynamic-range): the gain schedule is checked in flight
FX_KERNEL double inv(double r FX_RANGE(1e-6, 1e3)) { return 1.0 / r; }
