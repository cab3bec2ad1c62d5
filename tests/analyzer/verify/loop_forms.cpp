// Every loop form the subset accepts, verified against the float original as a C++ compiler
// compiles it: a trip count the frontend gets wrong (a `<=` loop one trip short survived
// every test before verify compared with the compiled source) shows as a difference.
// RUN: %exitcode %fxscale verify %s --trials=60 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

FX_KERNEL double le(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 0; i <= 3; ++i)
    s += 0.25 * x;
  return s;
}
FX_KERNEL double ge(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 3; i >= 0; --i)
    s += 0.25 * x;
  return s;
}
FX_KERNEL double gt(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 4; i > 0; i -= 1)
    s += 0.25 * x;
  return s;
}
FX_KERNEL double ne(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 0; i != 6; i += 2)
    s += 0.25 * x;
  return s;
}
FX_KERNEL double stepped(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 1; i < 8; i += 3)
    s += 0.25 * x;
  return s;
}
// CHECK: | `le` | 60 | 60 | 0 |
// CHECK-SAME: | same | clean |
// CHECK: | `ge` | 60 | 60 | 0 |
// CHECK-SAME: | same | clean |
// CHECK: | `gt` | 60 | 60 | 0 |
// CHECK-SAME: | same | clean |
// CHECK: | `ne` | 60 | 60 | 0 |
// CHECK-SAME: | same | clean |
// CHECK: | `stepped` | 60 | 60 | 0 |
// CHECK-SAME: | same | clean |
// CHECK: verify: clean
// CHECK: exit: 0
