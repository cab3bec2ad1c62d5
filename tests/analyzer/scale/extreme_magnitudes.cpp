// Magnitudes far from a word: a product of a tiny constant with large inputs next to terms
// of order 1e7 (its result is below the sum's LSB: the emitted shift of 82 bits was
// undefined behaviour, a SIGFPE in verify, and an error of 76 against a bound of 0.2), a
// denormal range (price selection hung), and a range of 1e308 (false reports in verify).
// RUN: %exitcode %fxscale analyze %s --kernels='gas|tiny' -- 2>&1 | FileCheck %s --check-prefix=LOST
// RUN: %exitcode %fxscale verify %s --kernels='gas|tiny' --trials=300 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// RUN: %exitcode %fxscale verify %s --kernels='gas|tiny' --trials=300 --target=truncating -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// RUN: %exitcode %fxscale analyze %s --kernels=huge -- 2>&1 | FileCheck %s --check-prefix=HUGE
#include "fx/annotate.h"

FX_KERNEL double gas(double n FX_RANGE(0, 1e3), double t FX_RANGE(0, 1e4), double p FX_RANGE(0, 1e7)) {
  return p + 1.38e-23 * n * t;
}
// LOST: extreme_magnitudes.cpp:[[@LINE-2]]:27: warning: the right operand of '+' is lost: its range [0, 1.38e-16] is entirely below the result's LSB 2^-7 (0.00781), so it always aligns to 0 [fx-operand-lost]
// LOST: exit: 0
FX_KERNEL double tiny(double x FX_RANGE(-1e-314, 1e-314)) { return x / 2.0 + x * x + 1.0; }
FX_KERNEL double huge(double x FX_RANGE(-1e308, 1e308)) { return x * 0.5; }
// HUGE: extreme_magnitudes.cpp:[[@LINE-1]]:30: error: 'huge::x' with range [-1e+308, 1e+308] is beyond the magnitudes fxscale prices (2^511): no price is safe [fx-overflow]
// HUGE: exit: 1
// VERIFY: | `gas` | 300 | 300 | 0 |
// VERIFY: | `tiny` | 300 | 300 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
