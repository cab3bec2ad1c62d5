// atan2, asin and acos: the accelerometer tilt of a complementary filter, written as a user
// would. The ranges are proven (atan2 of a box away from (0, 0): |roll| <= atan(12 / 2); asin/acos of a
// ratio in [-1, 1]), the emitted code calls the runtime's CORDIC, and verify holds it to the error
// bounds against the compiled float original. Outside their domains: fx-domain errors.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale analyze %s --format json -o %t/a.json -- && FileCheck %s --check-prefix=RANGE < %t/a.json
// RANGE: "name": "pitch_from_accel::return",
// RANGE: "range": [
// RANGE-NEXT: -1.5707963267948{{[0-9]*}},
// RANGE-NEXT: 1.5707963267948{{[0-9]*}}
// RANGE: "name": "roll_from_accel::return",
// RANGE: "range": [
// RANGE-NEXT: -1.405647649380{{[0-9]*}},
// RANGE-NEXT: 1.405647649380{{[0-9]*}}
// RUN: %fxscale emit %s -o %t/out -- && FileCheck %s --check-prefix=EMIT < %t/out/inverse_trig_fx.c
// EMIT: fx_atan2(
// EMIT: fx_asin(
// EMIT: fx_acos(
// RUN: %exitcode %fxscale verify %s --trials 3000 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: | `roll_from_accel` | 3000 | 3000 | 0 |
// VERIFY: | `pitch_from_accel` | 3000 | 3000 | 0 |
// VERIFY: | `tilt_cosine` | 3000 | 3000 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
// Outside the domain: a ratio that can pass 1, a box around (0, 0).
// RUN: sed -e 's|double g FX_RANGE(9.7, 9.9)|double g FX_RANGE(5, 9.9)|' %s > %t/ratio.cpp
// RUN: %exitcode %fxscale analyze %t/ratio.cpp -- 2>&1 | FileCheck %s --check-prefix=RATIO
// RATIO: error: asin of an argument range [{{.*}}] reaching outside [-1, 1]: clamp it first {{.*}}[fx-domain]
// RATIO: exit: 1
// RUN: sed -e 's|double az FX_RANGE(2.0, 12.0)|double az FX_RANGE(-1.0, 12.0)|' %s > %t/origin.cpp
// RUN: %exitcode %fxscale analyze %t/origin.cpp -- 2>&1 | FileCheck %s --check-prefix=ORIGIN
// ORIGIN: error: atan2 of a box containing (0, 0): {{.*}}[fx-domain]
// ORIGIN: exit: 1
#include "fx/annotate.h"
#include <cmath>

// roll from the lateral and vertical specific force (m/s^2): the vehicle stays upright
FX_KERNEL double roll_from_accel(double ay FX_RANGE(-12.0, 12.0), double az FX_RANGE(2.0, 12.0)) {
  return std::atan2(ay, az);
}

// pitch from the longitudinal specific force and the local gravity
FX_KERNEL double pitch_from_accel(double ax FX_RANGE(-9.7, 9.7), double g FX_RANGE(9.7, 9.9)) {
  return std::asin(ax / g);
}

// the angle between two unit vectors from their dot product
FX_KERNEL double tilt_cosine(double c FX_RANGE(-1.0, 1.0)) { return std::acos(c); }
