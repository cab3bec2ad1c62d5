// fx-lock-moved, its whole life in one place (docs/findings/fx-lock-moved.md): under
// analyze --lock, a locked price that no longer holds its value's range must move
// (scale/Scale.cpp), named with both prices. An error: exit 1, emit refuses. Its twins: a
// range that shrinks keeps its locked price quietly, one that grows within the word too.
// RUN: rm -rf %t && split-file %s %t && cp %t/acc_orig.cpp %t/acc.cpp
// The lock is a run of the same source file: each variant is written over it.
// RUN: cp %t/orig.cpp %t/k.cpp && %fxscale analyze %t/k.cpp --format json -o %t/lock.json --
// RUN: sed -e 's/FX_RANGE(-10, 10)/FX_RANGE(-30, 30)/' %t/orig.cpp > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES-DAG: k.cpp:2:18: error: the price of 'k::return' must move from its locked 2^-28 to 2^-27: its range [-15, 15] does not fit a 32-bit word at the locked price [fx-lock-moved]
// FIRES-DAG: k.cpp:2:27: error: the price of 'k::a' must move from its locked 2^-27 to 2^-26: its range [-30, 30] does not fit a 32-bit word at the locked price [fx-lock-moved]
// FIRES: exit: 1
// RUN: %exitcode %fxscale emit %t/k.cpp --lock %t/lock.json -o %t/gen -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: emit refuses to write code
// EMIT: exit: 1
// RUN: test ! -e %t/gen/k_fx.c
// RUN: sed -e 's/FX_RANGE(-10, 10)/FX_RANGE(-3, 3)/' %t/orig.cpp > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json --werror -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// RUN: sed -e 's/FX_RANGE(-10, 10)/FX_RANGE(-15, 15)/' %t/orig.cpp > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json --werror -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
// A value made a double word (FX_WIDE) after the lock: its word and interface moved with its
// declaration, which the lock names instead of keeping the 32-bit price in the double word.
// RUN: %fxscale analyze %t/acc.cpp --format json -o %t/acc.json --
// RUN: sed -e 's/double s = 0.0;/double s FX_WIDE = 0.0;/' %t/acc_orig.cpp > %t/acc.cpp
// RUN: %exitcode %fxscale analyze %t/acc.cpp --lock %t/acc.json -- 2>&1 | FileCheck %s --check-prefix=WIDE
// WIDE: acc.cpp:4:10: error: 'sum::s' is locked as a 32-bit value at 2^-14 but is now held in a double word (FX_WIDE): its word and price move with its declaration (an interface where it is one), now 2^-45 [fx-lock-moved]
// WIDE: note: suggested fix: accept the new price
// WIDE: exit: 1
//--- acc_orig.cpp
#include "fx/annotate.h"
struct In { double x[8] FX_RANGE(-100, 100); };
FX_KERNEL double sum(const In &in) {
  double s = 0.0;
  for (int i = 0; i < 8; ++i)
    s += in.x[i] * in.x[i];
  return s;
}
//--- orig.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double a FX_RANGE(-10, 10)) { return a * 0.5; }
