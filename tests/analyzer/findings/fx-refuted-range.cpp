// fx-refuted-range, its whole life in one place (docs/findings/fx-refuted-range.md): inputs
// inside their annotations that break an FX_RANGE on a stored value, found by the reference
// interpreter's search (exec/Refute.cpp, raised by driver/Pipeline.cpp) and named. An error:
// exit 1, emit refuses and writes nothing. Its twin, a contracting accumulator, is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:3:62: error: 'Acc::sum' leaves its annotation [-10, 10]: it is -11 when add is called with Acc::sum = -10, add::x = -1 [fx-refuted-range]
// FIRES: exit: 1
// RUN: %exitcode %fxscale emit -o %t/gen %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: emit refuses to write code
// EMIT: exit: 1
// RUN: test ! -e %t/gen/fires_fx.c
// The same through a scalar or an array taken by reference (an outsider's case: the search
// did not drive them, so `o = 10 * x` into `double &o FX_RANGE(-1, 1)` was only unproven,
// and the emitted code saturated where the float original returned 10).
// RUN: %exitcode %fxscale analyze %t/refs.cpp -- 2>&1 | FileCheck %s --check-prefix=REFS
// REFS: refs.cpp:2:78: error: 'gain::o' leaves its annotation [-1, 1]: it is -10 when gain is called with gain::x = -1, gain::o = -1 [fx-refuted-range]
// REFS: refs.cpp:4:8: error: 'leak::a[1]' leaves its annotation [-8, 8]: it is -9 when leak is called with leak::x = -1, leak::a[0] = -8, leak::a[1] = -8 [fx-refuted-range]
// REFS: exit: 1
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
struct Acc { double sum FX_RANGE(-10, 10); };
FX_KERNEL void add(Acc &a, double x FX_RANGE(-1, 1)) { a.sum = a.sum + x; }
//--- quiet.cpp
#include "fx/annotate.h"
struct Acc { double sum FX_RANGE(-10, 10); };
FX_KERNEL void add(Acc &a, double x FX_RANGE(-1, 1)) { a.sum = 0.5 * a.sum + x; }
//--- refs.cpp
#include "fx/annotate.h"
FX_KERNEL void gain(double x FX_RANGE(-1, 1), double &o FX_RANGE(-1, 1)) { o = 10 * x; }
FX_KERNEL void leak(double x FX_RANGE(-1, 1), double (&a)[2] FX_RANGE(-8, 8)) {
  a[1] = a[0] + x;
}
