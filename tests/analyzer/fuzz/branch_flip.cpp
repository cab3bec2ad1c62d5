// Reduced from a random program (fxfuzz seed 11000041): x1's dictated price 2^-10 rounds
// its whole range [-2.4e-4, 2.4e-4] to 0, so the fixed code takes the other side of the
// comparison than exact arithmetic does; the error bound of what the branch chooses now
// covers the jump between the arms (it was the arms' own errors, 1.3e-6, against a real
// difference of 567). Both for a conditional expression and for if/else.
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double sel(double x0 FX_RANGE(0.0, 0.625), double x1 FX_RANGE(-2.4e-4, 2.4e-4) FX_PRICE(1.0 / 1024)) {
  return -5.3e-9 <= x1 * 1e-4 ? 567.0 : x0 * 0.15;
}
FX_KERNEL double arms(double x0 FX_RANGE(0.0, 0.625), double x1 FX_RANGE(-2.4e-4, 2.4e-4) FX_PRICE(1.0 / 1024)) {
  double t = 0.0;
  if (x1 * 1e-4 >= -5.3e-9)
    t = 567.0;
  else
    t = x0 * 0.15;
  return t;
}
// CHECK: | `sel` | 300 | 300 | 0 |
// CHECK: | `arms` | 300 | 300 | 0 |
// CHECK: verify: clean
// CHECK: exit: 0
