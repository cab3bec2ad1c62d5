// Z3 proves what intervals and affine forms cannot: the scalar Kalman covariance update
// p r / (h^2 p + r) stays in [0, p] (here p <= 1). With --no-z3 the same store is unproven.
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s --allow-empty --check-prefix=Z3 -implicit-check-not='{{warning|error}}:'
// RUN: %fxscale analyze --no-z3 %s -- 2>&1 | FileCheck %s --check-prefix=NOZ3
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s --check-prefix=JSON
#include "fx/annotate.h"

struct Cov {
  double p FX_RANGE(0.0, 1.0);
};

FX_KERNEL void update(Cov &c, double h FX_RANGE(-2.0, 2.0), double r FX_RANGE(0.001, 1.0)) {
  c.p = c.p * r / (h * h * c.p + r);
  // NOZ3: z3.cpp:[[@LINE-1]]:7: warning: cannot prove 'Cov::p' stays inside the annotation [0, 1]
}
// Z3-NOT: warning
// JSON: "z3_proved": 1
