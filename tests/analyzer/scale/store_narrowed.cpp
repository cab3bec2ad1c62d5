// The value of an assignment holds only what it stores: the scalar Kalman covariance update
// p r / (h^2 p + r) has the interval range [0, 1000], but Z3 proves the store stays in its
// annotation [0, 1], so the quotient is that range and priced for it (2^-30, not the 2^-21
// that [0, 1000] needs, which lost 9 bits before the store). With --no-z3 the annotation is
// assumed, and the quotient rests on that assumption, priced the same.
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s
// RUN: %fxscale analyze --no-z3 --format=json %s -- | FileCheck %s --check-prefix=NOZ3
// RUN: %exitcode %fxscale verify --trials=300 %s -- 2>&1 | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"

struct Cov {
  double p FX_RANGE(0.0, 1.0);
};

FX_KERNEL void update(Cov &c, double h FX_RANGE(-2.0, 2.0), double r FX_RANGE(0.001, 1.0)) {
  c.p = c.p * r / (h * h * c.p + r);
}
// CHECK: "op": "div",
// CHECK: "price": 9.31322574615478{{[0-9]*}}e-10,
// CHECK-NEXT: "range": [
// CHECK-NEXT: 0,
// CHECK-NEXT: 1
// CHECK-NEXT: ],
// NOZ3: "op": "div",
// NOZ3: "price": 9.31322574615478{{[0-9]*}}e-10,
// NOZ3-NEXT: "range": [
// NOZ3-NEXT: 0,
// NOZ3-NEXT: 1
// VERIFY: | `update` | 300 | 300 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
