// A struct read by a kernel that writes another object of its type is an input from the
// caller, also when that other object is nested in a parameter (the state holds the
// estimates, `in` is an increment of the same type): its annotated range counts, not only
// the stores. Before the fix P::d was [-1, 1] from the stores alone, y was priced for
// [-2, 2], and in.d = 3 overflowed.
// RUN: %fxscale analyze %s --format table -- | FileCheck %s
// CHECK: | `P::d` | [-4, 4] | proven | 2^-28 |
// CHECK: | `St::y` | [-8, 8] | proven | 2^-27 |
// RUN: %exitcode %fxscale verify %s --trials 300 -- | FileCheck %s --check-prefix=VERIFY
// VERIFY: exit: 0
#include "fx/annotate.h"
#include <cmath>

struct P {
  double d FX_RANGE(-4, 4);
};
struct St {
  P xhat;
  double y FX_RANGE(-100, 100);
};
FX_KERNEL void a(P &out, double x FX_RANGE(-10, 10)) { out.d = fmin(fmax(x, -1.0), 1.0); }
FX_KERNEL void b(St &s, const P &in) {
  s.xhat.d = fmin(fmax(s.xhat.d + in.d, -1.0), 1.0);
  s.y = in.d * 2;
}
