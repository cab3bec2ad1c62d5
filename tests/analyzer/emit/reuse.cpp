// emit computes a common subexpression once, a loop-invariant value before its loop, and
// holds a loop's accumulator cell in a local across it;
// --no-reuse computes every expression where the source does. Neither changes a result:
// verify holds both forms against the float original, every kernel (those taking an array
// or a scalar by reference too).
// What blocks reuse: a write between
// the two uses, a loop that writes what the value reads (or a reference of a type that may
// name it), a use under an if, and a local of an inner scope with the same name.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale emit %s -o %t/on -- && FileCheck %s < %t/on/reuse_fx.c
// RUN: %fxscale emit %s --no-reuse -o %t/off -- && FileCheck %s --check-prefix=OFF < %t/off/reuse_fx.c
// Every temp is read: the emitted units build with -Wall -Wextra -Werror, in both forms.
// RUN: cc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -I%t/on -c %t/on/reuse_fx.c -o %t/on.o
// RUN: %fxscale emit %s --unroll=8 -o %t/unrolled -- && cc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -I%t/unrolled -c %t/unrolled/reuse_fx.c -o %t/unrolled.o
// RUN: %exitcode %fxscale verify %s --kernels='rewritten|shadowed' --trials 200 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// RUN: %exitcode %fxscale verify %s --kernels='rewritten|shadowed' --trials 200 --no-reuse -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean
// VERIFY: exit: 0
// RUN: %exitcode %fxscale verify %s --trials 200 -- 2>&1 | FileCheck %s --check-prefix=ALL
// RUN: %exitcode %fxscale verify %s --trials 200 --no-reuse -- 2>&1 | FileCheck %s --check-prefix=ALL
// ALL: | `twice` | 200 |
// ALL-NOT: not run
// ALL: verify: clean
// ALL: exit: 0
// Fewer multiplications with reuse, per call, as fxscale cost reads the emitted text.
// RUN: %fxscale cost %t/on/reuse_fx.c --format json | python3 -c "import json,sys; [print(f['name'], f['calls'].get('fx_mul', 0)) for f in json.load(sys.stdin)['functions']]" | FileCheck %s --check-prefix=COST-ON
// RUN: %fxscale cost %t/off/reuse_fx.c --format json | python3 -c "import json,sys; [print(f['name'], f['calls'].get('fx_mul', 0)) for f in json.load(sys.stdin)['functions']]" | FileCheck %s --check-prefix=COST-OFF
// COST-ON: twice 1
// COST-ON: scale4 5
// COST-OFF: twice 2
// COST-OFF: scale4 8
#include "fx/annotate.h"
#include <cmath>

struct Gains {
  double g FX_RANGE(0.5, 2);
  double h FX_RANGE(-1, 1);
};

// a * b in two statements: once.
// CHECK-LABEL: int32_t twice(
// CHECK: const int32_t fxt_1 = fx_mul(a, b, {{-?[0-9]+}}); /* common subexpression of line [[@LINE+8]] */
// CHECK: fx_add({{.*}}fxt_1
// CHECK: fx_sub({{.*}}fxt_1
// OFF-LABEL: int32_t twice(
// OFF-NOT: fxt_
// OFF: fx_mul(a, b
// OFF: fx_mul(a, b
FX_KERNEL double twice(double a FX_RANGE(-1, 1), double b FX_RANGE(-1, 1), double &out) {
  double s = a * b + 0.25; out = a * b - 0.25;
  return s;
}

// a2 changes between the two products: computed twice.
// CHECK-LABEL: int32_t rewritten(
// CHECK-NOT: fxt_
// CHECK: fx_mul(a2, b
// CHECK: fx_mul(a2, b
// CHECK-LABEL: void scale4(
FX_KERNEL double rewritten(double a FX_RANGE(-1, 1), double b FX_RANGE(-1, 1)) {
  double a2 = a;
  double s = a2 * b;
  a2 = 0.5 * a2;
  return s + a2 * b;
}

// k.g * k.h before the loop (y, a double[4], cannot name a part of k); x[i] * it in it.
// CHECK: const int32_t fxt_1 = fx_mul(k->g, k->h, {{-?[0-9]+}}); /* loop-invariant, from line [[@LINE+5]] */
// CHECK-NEXT: for (int32_t i = 0;
// CHECK: (*y)[i] = {{.*}}fx_mul((*x)[i], fxt_1
FX_KERNEL void scale4(const Gains &k, const double (&x)[4] FX_RANGE(-1, 1), double (&y)[4]) {
  for (int i = 0; i < 4; ++i)
    y[i] = x[i] * (k.g * k.h);
}

// out may be bound to k.g (a double of it): k.g * k.h stays in the loop.
// CHECK-LABEL: void aliased(
// CHECK-NOT: fxt_
// CHECK: for (int32_t i = 0;
// CHECK: fx_mul(k->g, k->h
FX_KERNEL void aliased(const Gains &k, double &out) {
  out = 0.0;
  for (int i = 0; i < 3; ++i)
    out += k.g * k.h;
}

// Under an if the product is not always computed: not hoisted, and not shared with the
// else branch.
// CHECK-LABEL: void guarded(
// CHECK-NOT: fxt_
// CHECK: for (int32_t i = 0;
// CHECK: if (
// CHECK: fx_mul(k->g, k->h
// CHECK: } else {
// CHECK: fx_mul(k->g, k->h
FX_KERNEL void guarded(const Gains &k, const double (&x)[4] FX_RANGE(-1, 1), double (&y)[4]) {
  for (int i = 0; i < 4; ++i) {
    if (x[i] > 0.0)
      y[i] = x[i] * (k.g * k.h);
    else
      y[i] = 0.5 * (k.g * k.h);
  }
}

// The inner t is another variable than the outer t: its product is its own.
// CHECK-LABEL: int32_t shadowed(
// CHECK: fx_sqr(t,
// CHECK: fx_sqr(t,
FX_KERNEL double shadowed(double a FX_RANGE(-1, 1)) {
  double t = a;
  double s = t * t;
  {
    double t = 0.5 * a;
    s += t * t;
  }
  return s;
}

// An accumulator cell of an inner loop (acc[j] over i): held in a local across it, loaded
// once before and stored once after.
// CHECK-LABEL: void colsum(
// CHECK: int32_t [[T:fxt_[0-9]+]] = acc[j]; /* acc[j] held in a local over the loop below */
// CHECK-NEXT: for (int32_t i = 0;
// CHECK-NEXT: [[T]] = fx_add([[T]],
// CHECK-NEXT: }
// CHECK-NEXT: acc[j] = [[T]];
FX_KERNEL void colsum(const double (&m)[3][3] FX_RANGE(-1, 1), double (&out)[3]) {
  double acc[3];
  for (int j = 0; j < 3; ++j) {
    acc[j] = 0.0;
    for (int i = 0; i < 3; ++i)
      acc[j] += m[i][j];
    out[j] = acc[j];
  }
}

// sin and cos of one angle: one fx_sincos (the same words as the two calls); with the
// angle rewritten between them, two calls.
// CHECK-LABEL: void rotate(
// CHECK: int32_t [[S:fxt_[0-9]+]], [[C:fxt_[0-9]+]]; /* sine and cosine of one angle: line [[@LINE+12]] */
// CHECK-NEXT: fx_sincos(th, {{-?[0-9]+}}, {{-?[0-9]+}}, {{-?[0-9]+}}, &[[S]], &[[C]]);
// CHECK-LABEL: void rotate2(
// CHECK-NOT: fx_sincos
// CHECK: fx_sin(
// CHECK: fx_cos(
// RUN: %fxscale emit %s -o %t/sc -- && %fxscale cost %t/sc/reuse_fx.c --format json | python3 -c "import json,sys; [print(f['name'], f['calls'].get('fx_sincos', 0), f['calls'].get('fx_sin', 0)) for f in json.load(sys.stdin)['functions']]" | FileCheck %s --check-prefix=SINCOS
// SINCOS: rotate 1 0
// SINCOS: rotate2 0 1
// (The rotated vector goes into its own array: a box rotated is not inside itself, and an
// FX_RANGE(-1, 1) on v written back was refuted once the search drove array references.)
FX_KERNEL void rotate(double th FX_RANGE(-3, 3), const double (&v)[2] FX_RANGE(-1, 1), double (&r)[2] FX_RANGE(-1.5, 1.5)) {
  const double s = sin(th), c = cos(th);
  const double x = c * v[0] - s * v[1];
  r[1] = s * v[0] + c * v[1];
  r[0] = x;
}
FX_KERNEL void rotate2(double th FX_RANGE(-1, 1), const double (&v)[2] FX_RANGE(-1, 1), double (&r)[2] FX_RANGE(-2, 2)) {
  double t = th;
  const double s = sin(t);
  t = 0.5 * t;
  const double c = cos(t);
  r[0] = c * v[0] - s * v[1];
}

// g * h invariant in both loops: one temp before the outer loop, and none for g or h alone
// inside it (their only uses are inside the hoisted product; an outsider's case: the
// operands were hoisted too, and the unused temps failed -Werror).
// CHECK-LABEL: void probe(
// CHECK: const int32_t [[GH:fxt_[0-9]+]] = fx_mul(in->g, in->h,
// CHECK-NEXT: for (int32_t i = 0;
// CHECK-NOT: = in->g;
// CHECK-NOT: = in->h;
// CHECK: [[GH]]
struct Probe {
  double A[3][4] FX_RANGE(-1.0, 1.0);
  double x[4] FX_RANGE(-1.0, 1.0);
  double g FX_RANGE(0.5, 1.0);
  double h FX_RANGE(-1.0, 1.0);
};
FX_KERNEL void probe(double (&y)[3], const Probe &in) {
  for (int i = 0; i < 3; ++i) {
    y[i] = 0.0;
    for (int j = 0; j < 4; ++j)
      y[i] += in.A[i][j] * in.x[j] * (in.g * in.h);
  }
}
