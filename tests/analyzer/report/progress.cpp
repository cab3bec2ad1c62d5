// Progress on stderr: each stage that starts 2 s into a run is named when stderr is a
// terminal; FXSCALE_PROGRESS=always names every stage (so this test sees them), =0 none.
// RUN: env FXSCALE_PROGRESS=always %fxscale verify %s --trials 20 -- 2>&1 | FileCheck %s
// CHECK: fxscale: [{{[0-9.]+}} s] ranges (interval, affine and Z3 analysis of every value)
// CHECK: fxscale: [{{[0-9.]+}} s] prices and error bounds
// CHECK: fxscale: [{{[0-9.]+}} s] checks and counterexample search
// CHECK: fxscale: [{{[0-9.]+}} s] emit
// CHECK: fxscale: [{{[0-9.]+}} s] verify: building the emitted code and the float original
// CHECK: fxscale: [{{[0-9.]+}} s] verify: k (kernel 1 of 1, 20 trials)
// A short run into a pipe says nothing; neither does FXSCALE_PROGRESS=0.
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s --check-prefix=QUIET --allow-empty
// RUN: env FXSCALE_PROGRESS=0 %fxscale analyze %s -- 2>&1 | FileCheck %s --check-prefix=QUIET --allow-empty
// QUIET-NOT: fxscale: [
#include "fx/annotate.h"
FX_KERNEL double k(double u FX_RANGE(-2, 2)) { return 0.5 * u * u; }
