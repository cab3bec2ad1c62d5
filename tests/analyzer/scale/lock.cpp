// analyze --lock: accepted prices are kept where the value's word still holds them, so an
// algorithm change does not move an interface the target team already has; a price that
// must move is an fx-lock-moved error naming the value. emit and verify honour the lock.
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/lock.json --
// Narrow an input: without the lock its price gets finer, with it the price stays.
// RUN: sed -e 's/FX_RANGE(-10, 10)/FX_RANGE(-3, 3)/' %s > %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/free.json --
// RUN: not %fxscale diff %t/lock.json %t/free.json | FileCheck %s --check-prefix=FREE
// FREE: prices moved
// FREE: k::a: 2^-27 -> 2^-29
// RUN: %fxscale analyze %t/k.cpp --lock %t/lock.json --format json -o %t/locked.json --
// RUN: not %fxscale diff %t/lock.json %t/locked.json | FileCheck %s --check-prefix=KEPT
// KEPT-NOT: prices moved
// KEPT: ranges shrunk
// KEPT-NOT: prices moved
// RUN: %fxscale emit %t/k.cpp --lock %t/lock.json -o %t/gen -- && FileCheck %s --check-prefix=EMIT < %t/gen/k_fx.h
// EMIT: returns at price 2^-27
// RUN: %exitcode %fxscale verify %t/k.cpp --lock %t/lock.json --trials 200 -- | FileCheck %s --check-prefix=VERIFY
// VERIFY: exit: 0
// Widen it beyond what the locked price holds: the values that must move are named.
// RUN: sed -e 's/FX_RANGE(-10, 10)/FX_RANGE(-30, 30)/' %s > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json -- 2>&1 | FileCheck %s --check-prefix=MOVE
// MOVE-DAG: error: the price of 'k::a' must move from its locked 2^-27 to 2^-26: its range [-30, 30] does not fit a 32-bit word at the locked price [fx-lock-moved]
// MOVE-DAG: error: the price of 'k::return' must move from its locked 2^-27 to 2^-26
// MOVE-DAG: note: suggested fix: accept the new price
// MOVE-NOT: 'k::b' must move
// MOVE: exit: 1
// RUN: %exitcode %fxscale emit %t/k.cpp --lock %t/lock.json -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=REFUSE
// REFUSE: emit refuses to write code
// REFUSE: exit: 1
#include "fx/annotate.h"

FX_KERNEL double k(double a FX_RANGE(-10, 10), double b FX_RANGE(-1, 1)) { return 0.75 * a + b * b; }
