// fx-lock-moved names what sets the word where it is the fixed-point values rather than the
// exact range: a saturation whose branch the fixed-point code may decide otherwise holds
// u's values in fixed point. Before, the message said "its range [-1, 1] does not fit a
// 32-bit word at the locked price" of 2^-27, which holds 16 (seventh newcomer's trial).
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/lock.json --
// RUN: sed -e 's/FX_RANGE(-2, 2)/FX_RANGE(-8, 8)/' %s > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json -- 2>&1 | FileCheck %s
// CHECK-DAG: error: the price of 'sat::out' must move from its locked 2^-27 to 2^-25: its range [-1, 1], whose fixed-point values reach [-32, 32] (a branch the fixed-point code may decide otherwise, or rounding past the range), does not fit a 32-bit word at the locked price [fx-lock-moved]
// CHECK-DAG: error: the price of 'sat::u' must move from its locked 2^-27 to 2^-25: its range [-32, 32] does not fit a 32-bit word at the locked price [fx-lock-moved]
// CHECK: exit: 1
#include "fx/annotate.h"
FX_KERNEL double sat(double x FX_RANGE(-2, 2)) {
  double u = 4 * x;
  double out;
  if (u > 1)
    out = 1;
  else if (u < -1)
    out = -1;
  else
    out = u;
  return out;
}
