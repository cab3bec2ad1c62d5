// Two FX_RANGE (or FX_PRICE) on one declaration: which holds is ambiguous, so it is an
// input error naming both (the second used to win silently). An annotation inherited by a
// later declaration of the same function is not a second one.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error:
#include "fx/annotate.h"

FX_KERNEL double twice(double x FX_RANGE(-1, 1) FX_RANGE(-100, 100)) { return x; }
// CHECK: annotated_twice.cpp:[[@LINE-1]]:49: error: FX_RANGE given twice on one declaration: which one holds is ambiguous [fx-annotation]
// CHECK: annotated_twice.cpp:[[@LINE-2]]:33: note: the other one is here
struct Adc {
  double v FX_PRICE(0.001) FX_PRICE(0.002) FX_RANGE(0, 3.3);
};
// CHECK: annotated_twice.cpp:[[@LINE-2]]:28: error: FX_PRICE given twice on one declaration
FX_KERNEL double read(const Adc &a) { return a.v; }

double half(double v) FX_RANGE(-0.5, 0.5);
double half(double v) FX_RANGE(-0.5, 0.5) { return 0.5 * v; } // quiet: the same range, redeclared
FX_KERNEL double use(double x FX_RANGE(-1, 1)) { return half(x); }
// CHECK: exit: 2
