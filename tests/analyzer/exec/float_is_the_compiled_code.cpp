// The reference interpreter (analyzer/exec) in float is the compiled original: verify runs
// the kernels compiled by a real C++ compiler and in exec's float mode on the same drawn
// inputs and compares every result and state cell ("original vs IR"); exec's long double
// mode is the exact reference every error bound is checked against. The kernels use each
// kind of operation: loops, branches, selects, integer arithmetic and truncation, math
// functions, a helper call and state.
// RUN: %exitcode %fxscale verify %s --trials=200 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"
#include <cmath>

struct Acc {
  double s FX_RANGE(-50.0, 50.0);
  double h[4] FX_RANGE(-3.0, 3.0);
};

double clip(double v FX_RANGE(-6.0, 6.0)) { return fmin(fmax(v, -3.0), 3.0); } // its argument reaches 5.5

FX_KERNEL double step(Acc &a, double x FX_RANGE(-2.0, 2.0), double y FX_RANGE(0.5, 2.0), int n FX_RANGE(0, 3)) {
  double acc = 0.0;
  for (int i = 0; i < 4; ++i) {
    acc += a.h[i] * (x - 0.25 * i);
    a.h[i] = clip(a.h[i] * 0.5 + x / y);
  }
  const int q = (int)(x * 2.5); // truncation toward zero, as C
  double b = q * 0.5 + n;
  if (acc > 1.0)
    b = b - sqrt(y);
  else
    b = b + sin(x) * cos(y);
  a.s = fmin(fmax(a.s * 0.9 + (x > 0.0 ? b : -b) * 0.1, -50.0), 50.0);
  return atan2(x, y) + exp(x * 0.5) - log(y) + fabs(b) * 0.01;
}
// CHECK: | `step` | 200 | {{[0-9]+}} | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 | 0 | same | clean |
// CHECK: verify: clean
// CHECK: exit: 0
