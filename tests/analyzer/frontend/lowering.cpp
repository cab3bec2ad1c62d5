// The IR the frontend produces: loops with their constant bounds, compound assignment
// and ++ as arithmetic, struct copies, ?: as select, constants folded by Clang, calls.
// RUN: %fxscale analyze --dump-ir %s -- | FileCheck %s
#include "fx/annotate.h"
#include <cmath>

constexpr int kN = 3;
constexpr double kHalf = 1.0 / 2;
struct V {
  double v[kN] FX_RANGE(-1.0, 1.0);
};
// CHECK: struct V {
// CHECK-NEXT:   v: real[3] range(-1, 1)

double twice(double x) { return x + x; }

FX_KERNEL void k(V &out, const V &in, int n FX_RANGE(0, 9)) {
  V tmp;
  tmp = in;
  for (int i = kN - 1; i >= 0; --i)
    out.v[i] += kHalf * tmp.v[i];
  out.v[0] = n > 4 ? twice(out.v[0]) : std::sqrt(std::fabs(out.v[1]));
}
// CHECK-LABEL: kernel k(ref out: V, cref in: V, n: int range(0, 9)) -> void {
// CHECK-NEXT:   var tmp: V
// CHECK-NEXT:   tmp = copy in
// CHECK-NEXT:   for i = 2 to -1 step -1 {
// CHECK-NEXT:     out.v[i] = add(out.v[i], mul(0.5, tmp.v[i]))
// CHECK-NEXT:   }
// CHECK-NEXT:   out.v[0] = select(gt(n, 4), call twice(out.v[0]), sqrt(fabs(out.v[1])))
// CHECK-LABEL: func twice(x: real) -> real {
// CHECK-NEXT:   return add(x, x)
