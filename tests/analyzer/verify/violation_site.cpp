// verify names where the emitted code first broke an fx::range (and, alike, where it first
// overflowed): the checked runtime keeps the site of the first event of each call, and the
// emitted line's comment names the source line. Here the fixed-point product rounds one LSB
// past an assumption whose bound is not on the price grid, which the exact value never does.
// RUN: %exitcode %fxscale verify %s --trials 2000 -- 2>&1 | FileCheck %s
// CHECK: | `tight` | 2000 | 2000 | 0 |
// CHECK: `tight`: the emitted code first broke an fx::range at violation_site.cpp:[[@LINE+8]] (violation_site_fx.c:{{[0-9]+}})
// CHECK: verify: FAILED
// CHECK: exit: 1
// RUN: %exitcode %fxscale verify %s --trials 2000 --format json -- | FileCheck %s --check-prefix=JSON
// JSON: "first_violation_at": "violation_site.cpp:[[@LINE+4]] (violation_site_fx.c:{{[0-9]+}})"
#include "fx/annotate.h"
FX_KERNEL double tight(double a FX_RANGE(-1.0, 1.0)) {
  const double t = 1.0 - 1e-9;
  return fx::range(a * t, -t, t) + 0.25;
}
