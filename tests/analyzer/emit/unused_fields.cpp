// A field no kernel reads or writes keeps the price of its annotation (a dictated price
// included) in the emitted interface, and says so: it was emitted as "[0, 0], price 2^0",
// so a caller converting through the header's price table used the wrong price.
// RUN: rm -rf %t && %fxscale emit %s -o %t -- && FileCheck %s < %t/fx_types.h
// RUN: FileCheck --check-prefix=PRICE %s < %t/fx_types.c
#include "fx/annotate.h"

struct In {
  double a FX_RANGE(-0.31, 0.31) FX_PRICE(0.001);
  double b FX_RANGE(-2, 2);
  double c FX_RANGE(-5, 5);
};
FX_KERNEL double half_b(const In &in) { return in.b * 0.5; }
// CHECK: struct In {
// CHECK-NEXT: int32_t a; /* not used by these kernels; annotated [-0.31, 0.31], price 0.001 (dictated) */
// CHECK-NEXT: int32_t b; /* [-2, 2], price 2^-29 */
// CHECK-NEXT: int32_t c; /* not used by these kernels; annotated [-5, 5], price 2^-28 */
// PRICE: const double fxp_In_a = 0.001;
// PRICE: const double fxp_In_c = 3.7252902984619141e-09;
