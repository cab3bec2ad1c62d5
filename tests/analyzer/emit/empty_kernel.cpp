// A kernel whose body lowers to nothing is still emitted (it used to be dropped, and verify
// then called glibc's step() and crashed).
// RUN: rm -rf %t && %fxscale emit %s -o %t -- && FileCheck %s --input-file=%t/empty_kernel_fx.c
// RUN: %exitcode %fxscale verify %s --trials=20 -- | FileCheck %s --check-prefix=VERIFY
#include "fx/annotate.h"

FX_KERNEL void step(double x FX_RANGE(-1, 1)) { (void)x; }
// CHECK: void step(int32_t x) {
// VERIFY: | `step` | 20 | 0 | 0 |
// VERIFY: verify: clean
// VERIFY: exit: 0
