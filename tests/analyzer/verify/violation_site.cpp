// verify names where the emitted code first broke an fx::range (and, alike, where it first
// overflowed): the checked runtime keeps the site of the first event of each call, and the
// emitted line's comment names the source line. Here c is dictated a coarse price, so the
// fixed c * 10 is up to 0.3125 past the assumed bound 3 that the exact 3 a never leaves: the
// fixed code breaks the assumption (five grid points past it at the operand's price).
// RUN: %exitcode %fxscale verify %s --trials 2000 -- 2>&1 | FileCheck %s
// CHECK: | `coarse` | 2000 | 2000 |
// CHECK: `coarse`: the emitted code first broke an fx::range at violation_site.cpp:[[@LINE+16]] (violation_site_fx.c:{{[0-9]+}})
// CHECK: verify: FAILED
// CHECK: exit: 1
// RUN: %exitcode %fxscale verify %s --trials 2000 --format json -- | FileCheck %s --check-prefix=JSON
// JSON: "first_violation_at": "violation_site.cpp:[[@LINE+12]] (violation_site_fx.c:{{[0-9]+}})"
//
// A bound off the price grid is not such a case: the fixed product a * t may round to the
// grid point just past t, which keeps the assumption (the checked build tests the grid
// points that enclose [lo, hi]; this failed verify before).
// RUN: %exitcode %fxscale verify %s --kernels=tight --trials 2000 -- 2>&1 | FileCheck %s --check-prefix=TIGHT
// TIGHT: | `tight` | 2000 | 2000 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 |
// TIGHT: verify: clean
// TIGHT: exit: 0
#include "fx/annotate.h"
FX_KERNEL double coarse(double a FX_RANGE(-1.0, 1.0)) {
  double c FX_PRICE(0.0625) = a * 0.3;
  return fx::range(c * 10.0, -3.0, 3.0) + 0.25;
}
FX_KERNEL double tight(double a FX_RANGE(-1.0, 1.0)) {
  const double t = 1.0 - 1e-9;
  return fx::range(a * t, -t, t) + 0.25;
}
