// exp and log as on-board code uses them: a barometric altitude from a pressure ratio, and a
// low-pass coefficient from a time constant. Ranges proven, the runtime's exp/log emitted,
// verify clean against the compiled float original; outside the domain, fx-domain errors.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale analyze %s --format table -- | FileCheck %s --check-prefix=RANGE
// -7400 log(p / p0) over p / p0 in [2500 / 105000, 110000 / 95000]: [-1084.87, 27658.76];
// exp(-0.01 / tau) over tau in [0.05, 5]: [exp(-0.2), exp(-0.002)].
// RANGE: | `altitude_m::return` | [-1084.86570901{{[0-9]*}}, 27658.7551752{{[0-9]*}}] | proven |
// RANGE: | `smoothing::return` | [0.81873075307{{[0-9]*}}, 0.99800199866{{[0-9]*}}] | proven |
// RUN: %fxscale emit %s -o %t/out -- && FileCheck %s --check-prefix=EMIT < %t/out/exp_log_fx.c
// EMIT: fx_log(
// EMIT: fx_exp(
// RUN: %exitcode %fxscale verify %s --trials 3000 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: | `altitude_m` | 3000 | 3000 | 0 |
// VERIFY: | `smoothing` | 3000 | 3000 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
// RUN: sed -e 's|double p FX_RANGE(2.5e3, 1.1e5)|double p FX_RANGE(0.0, 1.1e5)|' %s > %t/zero.cpp
// RUN: %exitcode %fxscale analyze %t/zero.cpp -- 2>&1 | FileCheck %s --check-prefix=ZERO
// ZERO: error: log of an argument range [0, {{.*}}] reaching zero or below [fx-domain]
// ZERO: exit: 1
// RUN: sed -e 's|std::exp(-0.01 / tau)|std::exp(10.0 / tau)|' %s > %t/big.cpp
// RUN: %exitcode %fxscale analyze %t/big.cpp -- 2>&1 | FileCheck %s --check-prefix=BIG
// BIG: error: exp of an argument range [2, 200] reaching 88: its result leaves every word [fx-domain]
#include "fx/annotate.h"
#include <cmath>

// altitude above the reference pressure level, isothermal atmosphere (scale height 7.4 km)
FX_KERNEL double altitude_m(double p FX_RANGE(2.5e3, 1.1e5), double p0 FX_RANGE(9.5e4, 1.05e5)) {
  return -7400.0 * std::log(p / p0);
}

// the coefficient of a first-order low-pass with time constant tau at a 10 ms step
FX_KERNEL double smoothing(double tau FX_RANGE(0.05, 5.0)) { return std::exp(-0.01 / tau); }
