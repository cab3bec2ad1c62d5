// A kernel verify cannot drive (a scalar or an array taken by reference: its wrapper passes
// structs only, for now) is named as not run, and the run is not clean (exit 1): its emitted
// code was never compared. Before, the table said "not run" and the summary "verify: clean"
// with exit 0. Selecting the kernels it can drive (--kernels) gives a clean run.
// RUN: %exitcode %fxscale verify %s --trials 50 -- 2>&1 | FileCheck %s --check-prefix=ALL
// ALL: | `normalise` | not run: a reference parameter that is not a struct ('uy')
// ALL: 1 kernel(s) not run, so their emitted code is not checked: normalise (a reference parameter that is not a struct ('uy'))
// ALL: verify: FAILED
// ALL: exit: 1
// RUN: not %fxscale verify %s --trials 50 --format=json -- | FileCheck %s --check-prefix=JSON
// JSON: "clean": false
// JSON: "name": "normalise"
// JSON: "unverifiable": true
// RUN: %exitcode %fxscale verify %s --kernels=scaled --trials 50 -- 2>&1 | FileCheck %s --check-prefix=SOME
// SOME: verify: clean
// SOME: exit: 0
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
