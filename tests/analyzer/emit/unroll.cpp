// emit --unroll=N unrolls each innermost loop of at most N iterations: each iteration a
// block of its own (its locals are its own), the induction variable a constant in it, so a
// per-element price is a constant shift instead of an exponent table. Loops with more
// iterations, and loops that hold another loop, are kept. The results do not change: verify
// holds the unrolled form against the float original (scale3; sums takes arrays by
// reference, which verify does not drive yet), and fxscale cost counts no loop.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale emit %s --unroll=3 -o %t/u -- && FileCheck %s < %t/u/unroll_fx.c
// RUN: %fxscale emit %s -o %t/k -- && FileCheck %s --check-prefix=KEPT < %t/k/unroll_fx.c
// RUN: %exitcode %fxscale verify %s --kernels=scale3 --trials 200 --unroll=3 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean
// VERIFY: exit: 0
// RUN: %exitcode %fxscale emit %s --unroll=-1 -o %t/bad -- 2>&1 | FileCheck %s --check-prefix=BAD
// BAD: fxscale: --unroll takes 0 to 64 iterations, not -1
// BAD: exit: 2
// RUN: not ls %t/bad
#include "fx/annotate.h"

struct Mix {
  double big FX_RANGE(-1000, 1000);
  double w[3];
};

// w's elements get their own prices (w[0] large, w[2] small): in the kept loop an exponent
// table, unrolled a constant shift per element.
// CHECK-NOT: static const int8_t fxe_
// CHECK-LABEL: void scale3(
// CHECK: /* for i from 0 below 3 by 1, unrolled */
// CHECK-NEXT: { /* i = 0 */
// CHECK: m->w[0] =
// CHECK: { /* i = 1 */
// CHECK: m->w[1] =
// CHECK: { /* i = 2 */
// CHECK: m->w[2] =
// KEPT: static const int8_t fxe_Mix_w[3]
// KEPT-LABEL: void scale3(
// KEPT: for (int32_t i = 0; i < 3; i += 1) {
// KEPT: fxe_Mix_w[i]
FX_KERNEL void scale3(Mix &m, double x FX_RANGE(-1, 1)) {
  const double g[3] = {500.0, 1.0, 0.001};
  for (int i = 0; i < 3; ++i) {
    double t = g[i] * x; // a local of the body: one per unrolled block
    m.w[i] = t;
  }
  m.big = m.w[0] + m.w[1];
}

// Five iterations, more than 3: kept. An outer loop holding a loop: kept, its inner one
// unrolled (2 iterations).
// CHECK-LABEL: int32_t sums(
// CHECK: for (int32_t i = 0; i < 5; i += 1) {
// CHECK: for (int32_t r = 0; r < 4; r += 1) {
// CHECK: /* for c from 0 below 2 by 1, unrolled */
// CHECK: { /* c = 1 */
// CHECK: (*a)[r][1]
FX_KERNEL double sums(const double (&v)[5] FX_RANGE(-1, 1), const double (&a)[4][2] FX_RANGE(-1, 1)) {
  double s = 0.0;
  for (int i = 0; i < 5; ++i)
    s += v[i];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 2; ++c)
      s += 0.125 * a[r][c];
  return s;
}
