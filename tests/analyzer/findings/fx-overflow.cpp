// fx-overflow, its whole life in one place (docs/findings/fx-overflow.md): a value no price
// holds (scale/Scale.cpp): an unbounded range, a magnitude beyond 2^511, a dictated price too
// fine for its range, an integer beyond the word. An error: exit 1, emit refuses and writes
// nothing, fx-allow cannot suppress it. Its twin (a divisor away from 0, a coarser dictated
// price, an integer inside the word) is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:2:18: error: 'ratio::return' has no finite range: no price is safe [fx-overflow]
// FIRES: fires.cpp:3:48: error: 'fine::x' with range [-4, 4] does not fit a 32-bit word at its dictated price 2^-31 (needs 35 bits) [fx-overflow]
// FIRES: fires.cpp:4:15: error: integer 'count::return' with range [0, 3e+09] exceeds a 32-bit word [fx-overflow]
// FIRES: fires.cpp:4:25: error: integer 'count::n' with range [0, 3e+09] exceeds a 32-bit word [fx-overflow]
// FIRES: fires.cpp:5:30: error: 'huge::x' with range [-1e+200, 1e+200] is beyond the magnitudes fxscale prices (2^511): no price is safe [fx-overflow]
// FIRES: fires.cpp:5:68: error: the product has no finite range: no price is safe [fx-overflow]
// FIRES: fires.cpp:7:18: error: 'cap::return' has no finite range: no price is safe [fx-overflow]
// FIRES: fires.cpp:7:63: error: 'cap::big' has no finite range: no price is safe [fx-overflow]
// FIRES: fires.cpp:7:73: error: the constant +infinity has no finite value: no price holds it [fx-overflow]
// FIRES: exit: 1
// RUN: not %fxscale analyze --format sarif %t/fires.cpp -- | FileCheck %s --check-prefix=SARIF
// SARIF: "level": "error"
// SARIF: "ruleId": "fx-overflow"
// RUN: %exitcode %fxscale emit -o %t/gen %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: emit refuses to write code
// EMIT: exit: 1
// RUN: test ! -e %t/gen/fires_fx.c
// RUN: %exitcode %fxscale analyze %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED
// ALLOWED: allowed.cpp:2:4: error: fx-allow(fx-overflow) cannot suppress an error-level finding
// ALLOWED: allowed.cpp:3:25: error: integer 'count::n' with range [0, 3e+09] exceeds a 32-bit word [fx-overflow]
// ALLOWED: exit: 1
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
FX_KERNEL double ratio(double a FX_RANGE(-1, 1), double b FX_RANGE(-1, 1)) { return a / b; }
FX_KERNEL double fine(double x FX_RANGE(-4, 4) FX_PRICE(0x1p-31)) { return x * 0.5; }
FX_KERNEL int count(int n FX_RANGE(0, 3e9)) { return n; }
FX_KERNEL double huge(double x FX_RANGE(-1e200, 1e200)) { return x * x * x; }
// a constant infinity: it was "the result of 'const' has no finite range"
FX_KERNEL double cap(double x FX_RANGE(-1, 1)) { const double big = 1.0 / 0.0; return x < 0.5 ? x : big; }
//--- quiet.cpp
#include "fx/annotate.h"
FX_KERNEL double ratio(double a FX_RANGE(-1, 1), double b FX_RANGE(0.5, 1)) { return a / b; }
FX_KERNEL double fine(double x FX_RANGE(-4, 4) FX_PRICE(0x1p-28)) { return x * 0.5; }
FX_KERNEL int count(int n FX_RANGE(0, 2e9)) { return n; }
//--- allowed.cpp
#include "fx/annotate.h"
// fx-allow(fx-overflow): the caller never passes more
FX_KERNEL int count(int n FX_RANGE(0, 3e9)) { return n; }
