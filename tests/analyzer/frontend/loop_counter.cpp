// A loop counter whose last increment leaves its type (undefined in C++, an endless loop
// in the emitted C, where the analysis counted 2 trips) is outside the subset.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error:
#include "fx/annotate.h"

FX_KERNEL double wraps(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 0; i < 2147483647; i += 2147483600)
    s += x;
  return s;
}
// CHECK: loop_counter.cpp:[[@LINE-4]]:3: error: a for loop whose counter leaves its type's range (its last increment makes it 4294967200, beyond [-2147483648, 2147483647]) is outside the subset fxscale supports [fx-unsupported]
FX_KERNEL double fits(double x FX_RANGE(-1, 1)) { // quiet: the last increment is 2147482000
  double s = 0;
  for (int i = 0; i < 2147482000; i += 1073741000)
    s += x;
  return s;
}
FX_KERNEL double down(double x FX_RANGE(-1, 1)) { // quiet
  double s = 0;
  for (int i = 3; i >= 0; --i)
    s += x;
  return s;
}
// CHECK: exit: 2
