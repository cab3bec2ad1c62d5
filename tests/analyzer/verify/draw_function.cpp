// FX_DRAW: a kernel whose inputs must satisfy what ranges cannot state (here a unit
// quaternion, which its fx::range on the norm assumes) is verified through the user's own
// draw function, compiled with the float original: every drawn set of inputs passes
// through it before it is quantised. Without it every trial breaks the fx::range and is
// rejected (verify fails: nothing was tested); a draw function that moves an input outside
// its annotation has its trials rejected too.
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
// RUN: sed -e 's/^FX_DRAW(attitude_step) //' %s > %t.cpp
// RUN: %exitcode %fxscale verify %t.cpp --trials=300 -- -I%fx_include 2>&1 | FileCheck --check-prefix=NODRAW %s
// RUN: sed -e 's|q.z /= n;|q.z /= n; q.w = 2.0;|' %s > %t.bad.cpp
// RUN: %exitcode %fxscale verify %t.bad.cpp --trials=300 -- -I%fx_include 2>&1 | FileCheck --check-prefix=OUTSIDE %s
// RUN: %fxscale verify %s --trials=50 --format=json -- | FileCheck --check-prefix=JSON %s
#include "fx/annotate.h"
#include <cmath>

struct Quat {
  double w FX_RANGE(-1.0, 1.0), x FX_RANGE(-1.0, 1.0), y FX_RANGE(-1.0, 1.0), z FX_RANGE(-1.0, 1.0);
};

// One attitude step: q += 0.5 q (0, w dt), renormalised. The norm is stated, not derived:
// the caller keeps q a unit quaternion.
FX_KERNEL void attitude_step(Quat &q, double wx FX_RANGE(-0.5, 0.5), double wy FX_RANGE(-0.5, 0.5),
                             double wz FX_RANGE(-0.5, 0.5)) {
  const double h = 0.5 * 0.01;
  const double w = q.w - h * (q.x * wx + q.y * wy + q.z * wz);
  const double x = q.x + h * (q.w * wx + q.y * wz - q.z * wy);
  const double y = q.y + h * (q.w * wy - q.x * wz + q.z * wx);
  const double z = q.z + h * (q.w * wz + q.x * wy - q.y * wx);
  const double n = fx::range(std::sqrt(w * w + x * x + y * y + z * z), 0.999, 1.001);
  q.w = fmin(fmax(w / n, -1.0), 1.0);
  q.x = fmin(fmax(x / n, -1.0), 1.0);
  q.y = fmin(fmax(y / n, -1.0), 1.0);
  q.z = fmin(fmax(z / n, -1.0), 1.0);
}

// verify: a unit quaternion from the four components it drew
FX_DRAW(attitude_step) void unit_quaternion(Quat &q, double &, double &, double &) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  q.w /= n;
  q.x /= n;
  q.y /= n;
  q.z /= n;
}
// CHECK: | `attitude_step` | 300 | 1200 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 | 0 | same | clean |
// CHECK: `attitude_step`: inputs drawn through `unit_quaternion` (FX_DRAW); 0 trials rejected
// CHECK: verify: clean
// CHECK: exit: 0
// NODRAW: | `attitude_step` | 300 | 0 | 0 |
// NODRAW: verify: FAILED (attitude_step: every trial rejected); 300 trials rejected: their inputs break an fx::range
// NODRAW: exit: 1
// The table's rejected column counts them too (it said 0).
// OUTSIDE: | `attitude_step` | 300 | 0 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 | 300 |
// OUTSIDE: `attitude_step`: inputs drawn through `unit_quaternion` (FX_DRAW); 300 trials rejected
// OUTSIDE: verify: FAILED
// OUTSIDE: exit: 1
// JSON: "draw": "unit_quaternion",
// JSON: "draw_rejected": 0,
