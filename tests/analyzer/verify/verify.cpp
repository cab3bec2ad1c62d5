// fxscale verify: the emitted code, built in checked mode (and replayed in a UBSan build),
// against the float original compiled from this file by a real compiler and the exact (long
// double) reference, on real inputs drawn inside the annotations (quantised for the fixed
// code by the target's rounding). A kernel named `step` (as glibc's legacy step()) is still the
// emitted one. The second kernel's fx::range is false for most inputs: verify rejects those
// trials and says how many.
// RUN: %exitcode %fxscale verify %s --kernels=step --trials=500 -- | FileCheck %s --check-prefix=CLEAN
// RUN: %exitcode %fxscale verify %s --kernels=step --trials=50 --format=json -- | FileCheck %s --check-prefix=JSON
// RUN: %exitcode %fxscale verify %s --trials=500 -- | FileCheck %s --check-prefix=BROKEN
// RUN: %exitcode %fxscale verify %s --trials=0 -- 2>&1 | FileCheck %s --check-prefix=USAGE
// RUN: %exitcode %fxscale verify %s --cc=/nonexistent/cc -- 2>&1 | FileCheck %s --check-prefix=NOCC
// Given inputs: one call per line (empty fields drawn); a value outside its range is an
// input error at its line.
// RUN: printf 'kernel,step::x,Filt::y,Filt::n\nstep,0.5,1.0,3\nstep,-1,,\n' > %t.csv
// RUN: %exitcode %fxscale verify %s --inputs %t.csv -- | FileCheck %s --check-prefix=GIVEN
// RUN: printf 'kernel,step::x\nstep,3\n' > %t.bad.csv
// RUN: %exitcode %fxscale verify %s --inputs %t.bad.csv -- 2>&1 | FileCheck %s --check-prefix=OUTSIDE
// A row shorter than the header is an input error too (it was completed by drawn values);
// and so is one longer.
// RUN: printf 'kernel,step::x,Filt::y,Filt::n\nstep,0.5,1.0,3\nstep,-1\n' > %t.short.csv
// RUN: %exitcode %fxscale verify %s --inputs %t.short.csv -- 2>&1 | FileCheck %s --check-prefix=SHORT
// SHORT: .csv:3: 1 field(s) where the header names 3 (an empty field, 'k,0.5,,', draws that value)
// SHORT: exit: 2
// RUN: printf 'kernel,step::x\nstep,0.5,1\n' > %t.long.csv
// RUN: %exitcode %fxscale verify %s --inputs %t.long.csv -- 2>&1 | FileCheck %s --check-prefix=LONG
// LONG: .csv:2: more fields than the header names
// LONG: exit: 2
// RUN: printf 'kernel,step::return\nstep,1\n' > %t.computed.csv
// RUN: %exitcode %fxscale verify %s --inputs %t.computed.csv -- 2>&1 | FileCheck %s --check-prefix=COMPUTED
#include "fx/annotate.h"

#include <cmath>

struct Filt {
  double y FX_RANGE(-2.0, 2.0);
  double n FX_RANGE(0.0, 64.0);
};

FX_KERNEL double step(Filt &f, double x FX_RANGE(-1.0, 1.0)) {
  f.y = fmin(fmax(0.75 * f.y + 0.5 * x, -2.0), 2.0);
  f.n = fmin(f.n + 1.0, 64.0);
  return f.y * f.y;
}

FX_KERNEL double wrong(double a FX_RANGE(-1.0, 1.0), double b FX_RANGE(-1.0, 1.0)) {
  return fx::range(a + b, -0.5, 0.5) * 2.0;
}
// CLEAN: | `step` | 500 | 1500 | 0 |
// CLEAN: verify: clean
// CLEAN: exit: 0
// JSON: "clean": true,
// JSON: "above_bound": 0,
// JSON: "assumptions_violated_fixed": 0,
// JSON: "name": "step",
// JSON: "overflows": 0,
// JSON: exit: 0
// BROKEN: | `step` | 500 | 1500 | 0 |
// Trials whose inputs break the fx::range are rejected (counted apart, not compared): the
// emitted code is compared on the others, against the compiled float original and the exact
// IR, and is clean there.
// BROKEN: | `wrong` | 500 | {{[1-9][0-9]*}} | 0 |
// BROKEN-SAME: | 0 | 0 | 0 / {{[1-9][0-9]*}} | {{[1-9][0-9]*}} | same | clean |
// BROKEN: verify: clean ({{[1-9][0-9]*}} trials rejected: their inputs break an fx::range or fx::assume)
// BROKEN: exit: 0
// USAGE: --trials must be at least 1
// USAGE: exit: 2
// GIVEN: | `step` | 2 | 6 | 0 |
// A kernel the inputs file has no rows for is not run, so not compared: the run fails.
// GIVEN: | `wrong` | not run: no rows in the inputs file (--kernels selects the ones it has rows for)
// GIVEN: verify: FAILED
// GIVEN: exit: 1
// OUTSIDE: .csv:2: step::x = 3 is outside the range the analysis covers
// OUTSIDE: exit: 2
// NOCC: the emitted code does not build with '/nonexistent/cc'
// NOCC: exit: 2
// COMPUTED: .csv:2: step::return is not an input or state value
// COMPUTED: exit: 2
