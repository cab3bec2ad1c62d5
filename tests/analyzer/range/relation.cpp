// fx::assume(rel): a relation among values in scope that intervals cannot state. Z3 proves
// it or it is assumed (an fx-unproven-range warning, and what it proves is assumed, naming
// it); either way later fx::range statements and annotations may be proven from it.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s --check-prefix=JSON
// RUN: %exitcode %fxscale analyze --no-z3 %s -- 2>&1 | FileCheck %s --check-prefix=NOZ3
// The IR's `relate` statement reads back, and analyses the same from the IR file:
// RUN: %fxscale analyze --dump-ir=located %s -- > %t.fxir && %fxscale analyze --dump-ir=located %t.fxir | diff %t.fxir -
// RUN: %exitcode %fxscale analyze %t.fxir 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

// A Kalman gain s / (p + 1) with s^2 <= p (|S phi| <= |phi|): |gain| <= sqrt(p) / (p + 1) <=
// 1/2, which intervals put at [-100, 100]. The relation itself is not provable from the
// ranges: assumed.
FX_KERNEL double gain(double s FX_RANGE(-100, 100), double p FX_RANGE(0, 10000)) {
  fx::assume(s * s <= p);
  // CHECK: relation.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven: the analysis assumes it where it uses it (fxscale verify's reference run rejects and counts the trials that break it: your own runs must show none) [fx-unproven-range]
  // NOZ3: relation.cpp:[[@LINE-2]]:3: warning: fx::assume is not used: the analysis cannot tie it to the values it reads (Z3 is off, it reads a value before it is set, or an array element at an index the analysis does not know); it neither proves nor uses it [fx-unproven-range]
  return fx::range(s / (p + 1.0), -0.5, 0.5);
  // NOZ3: relation.cpp:[[@LINE-1]]:10: warning: fx::range assumption not proven
}

// A unit vector's components: |x y| <= (x^2 + y^2) / 2 <= 1/2, and the product stored to an
// annotated local. A relation on the kernel's inputs, assumed.
FX_KERNEL double unit(double x FX_RANGE(-1, 1), double y FX_RANGE(-1, 1)) {
  fx::assume(x * x + y * y <= 1.0 && x + y <= 1.5);
  // CHECK: relation.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven
  double xy FX_RANGE(-0.5, 0.5) = x * y;
  // NOZ3: relation.cpp:[[@LINE-1]]:10: warning: cannot prove 'unit::xy' stays inside the annotation
  return xy;
}

// A relation Z3 proves (a square's bound from x's range, and the sum of two squares against
// one): quiet, and what it proves stays proven (y^2 / (q + 1) <= 0.25 / 1.25, intervals 0.25).
FX_KERNEL double proven(double x FX_RANGE(-0.5, 0.5), double y FX_RANGE(-0.5, 0.5)) {
  const double q = x * x + y * y;
  fx::assume(x * x <= 0.25 && y * y <= q);
  return fx::range(y * y / (q + 1.0), 0.0, 0.2);
}

// A relation inside a branch holds only there: after the branch the fx::range is not proven.
FX_KERNEL double branch(double s FX_RANGE(-100, 100), double p FX_RANGE(0, 10000), int mode FX_RANGE(0, 1)) {
  double g = 0.0;
  if (mode > 0) {
    fx::assume(s * s <= p);
    // CHECK: relation.cpp:[[@LINE-1]]:5: warning: fx::assume relation not proven
    g = fx::range(s / (p + 1.0), -0.5, 0.5);
  }
  return fx::range(s / (p + 1.0), -0.5, 0.5) + g;
  // CHECK: relation.cpp:[[@LINE-1]]:10: warning: fx::range assumption not proven: the value's range is [-100, 100]
}
// A bound on one value (h P h^T >= 0: P is positive semi-definite) narrows its range as a
// branch's condition would, with Z3 or without: the divisor then excludes zero (without the
// relation, an fx-domain error).
FX_KERNEL double innovation(double hph FX_RANGE(-1, 1), double r FX_RANGE(0.01, 1)) {
  fx::assume(hph >= 0.0);
  // CHECK: relation.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven
  // NOZ3: relation.cpp:[[@LINE-2]]:3: warning: fx::assume relation not proven
  return 1.0 / (hph + r);
}
// CHECK: exit: 0
// NOZ3: exit: 0

// JSON-LABEL: "name": "gain::return",
// JSON: "origin": "assumed",
// JSON-NEXT: "origin_reason": "rests on the fx::assume relation at {{.*}}relation.cpp:{{[0-9]+}}:
// JSON-LABEL: "name": "innovation::return",
// JSON: "origin": "assumed",
// JSON-NEXT: "origin_reason": "rests on the fx::assume relation at {{.*}}relation.cpp:{{[0-9]+}}:
// JSON: "range": [
// JSON-NEXT: 0.5,
// JSON-NEXT: 100
// JSON-LABEL: "name": "proven::return",
// JSON: "origin": "proven",
// JSON-LABEL: "name": "unit::xy",
// JSON: "origin": "assumed",
// JSON-NEXT: "origin_reason": "rests on the fx::assume relation at {{.*}}relation.cpp:{{[0-9]+}}:
