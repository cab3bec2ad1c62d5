// fxscale cost prices code under the target it names; code emitted for a target of the other
// rounding calls other runtime routines, so costing it there is an error at the file, exit 2
// (it was costed without a word: a newcomer's trial). Under a target of its rounding it is costed.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale emit %s -o %t/near --
// RUN: %fxscale emit %s --target truncating -o %t/trunc --
// RUN: %exitcode %fxscale cost %t/near/target_rounding_fx.c --target truncating 2>&1 | FileCheck %s --check-prefix=NEAR
// NEAR: fxscale cost: error: {{.*}}near/target_rounding_fx.c was emitted for a target that rounds to nearest; --target truncating rounds by truncation
// NEAR: exit: 2
// RUN: %exitcode %fxscale cost %t/trunc/target_rounding_fx.c 2>&1 | FileCheck %s --check-prefix=TRUNC
// TRUNC: fxscale cost: error: {{.*}}trunc/target_rounding_fx.c was emitted for a target that rounds by truncation; --target malachite3 rounds to nearest
// TRUNC: exit: 2
// RUN: %exitcode %fxscale cost %t/trunc/target_rounding_fx.c --target truncating 2>&1 | FileCheck %s --check-prefix=OK
// RUN: %exitcode %fxscale cost %t/near/target_rounding_fx.c 2>&1 | FileCheck %s --check-prefix=OK
// OK: halve |
// OK: exit: 0
#include "fx/annotate.h"

FX_KERNEL double halve(double x FX_RANGE(-1, 1)) { return 0.5 * x; }
