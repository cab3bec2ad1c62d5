// Dictated prices that are not powers of two, on an input, a result, a stored field and a
// helper's parameter: each is converted once by a constant multiplication, and the emitted
// code matches its float original. (Before the fix, `h` converted x at price 3 straight to
// its product's price 2^-22 and overflowed; `r`'s FX_PRICE(0.001) was emitted at 2^-10, as
// was every store into a dictated non-power-of-two field.)
// RUN: rm -rf %t && %fxscale emit %s -o %t -- && FileCheck %s --input-file=%t/dictated_prices_fx.c
// RUN: %exitcode %fxscale verify %s --trials=400 -- | FileCheck %s --check-prefix=VERIFY
// RUN: %exitcode %fxscale verify %s --trials=400 --target=truncating -- | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"

struct Dac {
  double out FX_PRICE(0.0025) FX_RANGE(-5.0, 5.0); // a DAC with 2.5 mV steps
};

double half(double v FX_PRICE(0.01) FX_RANGE(-20.0, 20.0)) { return 0.5 * v; }

FX_KERNEL double h(double x FX_RANGE(-1000, 1000) FX_PRICE(3)) { return x * 0.5; }
// CHECK-LABEL: int32_t h(int32_t x)
// CHECK: fx_rescale_const(x,
FX_KERNEL double r(double x FX_RANGE(-1, 1)) FX_PRICE(0.001) { return x * 0.5; }
// CHECK-LABEL: int32_t r(int32_t x)
// CHECK: return fx_rescale_const(
FX_KERNEL void drive(Dac &d, double u FX_RANGE(-4.0, 4.0)) { d.out = 1.25 * half(u); }
// CHECK-LABEL: void drive(
// CHECK: d->out = fx_rescale_const(
// VERIFY: | `h` | 400 | 400 | 0 |
// VERIFY: | `r` | 400 | 400 | 0 |
// VERIFY: | `drive` | 400 | 400 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
