// verify drives every kind of reference parameter: a scalar (`double &ux`), an array, a
// double-word array (FX_WIDE), an array of structs, and a struct. Each is drawn from its
// range, passed to the emitted code, the float original and the interpreters, and every cell
// written back is compared. Before, a kernel taking a scalar or an array by reference was
// "not run" (and the run not clean): its emitted code was never compared.
// RUN: %exitcode %fxscale verify %s --trials 300 -- 2>&1 | FileCheck %s
// CHECK: | `normalise` | 300 | 600 | 0 |
// CHECK: | `scaled` | 300 | 600 | 0 |
// CHECK: | `leaky` | 300 | 900 | 0 |
// CHECK: | `pairs` | 300 | 1200 | 0 |
// CHECK-NOT: not run
// CHECK: verify: clean
// CHECK: exit: 0
// RUN: %fxscale verify %s --trials 50 --format=json -- | FileCheck %s --check-prefix=JSON
// JSON: "clean": true
// JSON-NOT: "unverifiable": true
// JSON: "worst_diff_lsb_value": "{{[^"]+}}"
// Replayed from a row of the inputs file, as for any kernel.
// RUN: rm -rf %t && mkdir -p %t
// RUN: printf 'kernel,normalise::x,normalise::y\nnormalise,1.2,-1.6\n' > %t/row.csv
// RUN: %exitcode %fxscale verify %s --kernels=normalise --inputs %t/row.csv -- 2>&1 | FileCheck %s --check-prefix=ROW
// ROW: | `normalise` | 1 | 2 | 0 |
// ROW: verify: clean
#include "fx/annotate.h"
#include <cmath>

struct Unit {
  double ux FX_RANGE(-1, 1), uy FX_RANGE(-1, 1);
};

FX_KERNEL void normalise(double x FX_RANGE(-3, 3), double y FX_RANGE(-3, 3), double &ux, double &uy) {
  const double n = std::sqrt(x * x + y * y + 0.01);
  ux = x / n;
  uy = y / n;
}

FX_KERNEL void scaled(Unit &u, double g FX_RANGE(0, 0.5)) {
  u.ux = g * u.ux;
  u.uy = g * u.uy;
}

// a double-word state: each cell contracts, so the annotation holds
FX_KERNEL void leaky(double x FX_RANGE(-1, 1), double (&s)[3] FX_RANGE(-1000, 1000) FX_WIDE) {
  for (int i = 0; i < 3; ++i)
    s[i] = 0.999 * s[i] + 1e-3 * x;
}

struct Pair {
  double a FX_RANGE(-4, 4);
  double b FX_RANGE(-1000, 1000) FX_WIDE;
};
FX_KERNEL void pairs(Pair (&p)[2], double x FX_RANGE(-1, 1)) {
  p[0].a = 0.5 * p[1].a + x;
  p[1].b = 0.25 * p[0].b + 1e-3 * x;
}
