// Found by the random programs: `c ? in.a : x` of two lvalues is an lvalue in C++ and was
// refused as "a place of kind 'ConditionalOperator'"; it is the choice of two loads. A
// non-void kernel that can reach the end of its body without a return (undefined in C++,
// and the compiled original then ran on without end) is an error at its line.
// RUN: %exitcode %fxscale verify %s --kernels=pick --trials=200 -- 2>&1 | FileCheck %s
// RUN: %exitcode %fxscale analyze %s --kernels=noret -- 2>&1 | FileCheck %s --check-prefix=NORET
#include "fx/annotate.h"

struct In {
  double a FX_RANGE(-3, 3);
  double b FX_RANGE(0, 1);
};
FX_KERNEL double pick(const In &in, double x FX_RANGE(-2, 2)) {
  return (in.b > 0.5 ? in.a : x) + (x < 0 ? (in.a > 0 ? in.b : in.a) : x);
}
// CHECK: | `pick` | 200 | 200 | 0 |
// CHECK: verify: clean
FX_KERNEL double noret(double x FX_RANGE(-1, 1)) {
  if (x > 0)
    return x;
}
// NORET: lvalue_conditional.cpp:[[@LINE-4]]:18: error: 'noret' can reach the end of its body without returning a value (undefined in C++) [fx-unsupported]
// NORET: exit: 2
