// A struct type has one price per field wherever it is used: a field's range is the hull
// over every role the type plays. In `f`, `rate` is read while another Vec3 is written: the
// two are different objects and `rate` comes from the caller, so Vec3::v keeps its annotated
// range although the only stores are 1000 times smaller. (A struct a kernel only reads, with
// no other object of its type written, is the kernels' shared state, as `g` reads it; `s` is
// state, refined from its stores.) (Before the fix Vec3::v was narrowed to [-0.01, 0.01] and rate = 5 gave 1.5e-5.)
// RUN: %fxscale analyze %s --format=table -- | FileCheck %s
// RUN: %exitcode %fxscale verify %s --trials=200 -- | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"

struct Vec3 {
  double v[3] FX_RANGE(-10, 10);
};
struct Acc {
  double s FX_RANGE(-100, 100);
};

FX_KERNEL void f(const Vec3 &rate, Vec3 &out) {
  for (int i = 0; i < 3; ++i)
    out.v[i] = rate.v[i] * 0.001;
}
FX_KERNEL void g(Vec3 &rate, Acc &a) { a.s = 0.5 * rate.v[0]; }
// CHECK: | `Acc::s` | [-5, 5] | proven |
// CHECK: | `Vec3::v[0]` ... `Vec3::v[2]` (3 cells) | [-10, 10] | proven | 2^-27 |
// VERIFY: verify: clean
// VERIFY: exit: 0
