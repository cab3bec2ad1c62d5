// fxscale cost on C written by hand in the emitted form, with counts known from its text:
// k's loop runs 4 times (fx_add, fx_rescale by 2 bits and a load of x[i] each, plus the
// loop's add, test and branch), then one test and branch, then either fx_sub of helper(y)
// (sub 1 + call 5 + helper's fx_mul 10 = 16 cycles) or a store of tbl[0] (3 cycles).
// Loop: 4 * (1 + 1 + 2 + 1 + 1 + 1) + the last test and branch 2 = 30; the if 2: worst 48,
// best 35.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale cost %inputs/cost_unit.c --target %inputs/cost_target.target | FileCheck %s
// CHECK: machine time per call under target round-figures
// CHECK: helper | 10 | = | 10.000 |
// CHECK: k | 48 | 35 | 48.000 |
// early: the test and branch (2), then either a return (best: 2) or fx_mul (worst: 12).
// CHECK: early | 12 | 2 | 12.000 |
// RUN: %fxscale cost %inputs/cost_unit.c --target %inputs/cost_target.target --format json -o %t/c.json
// RUN: FileCheck %s --check-prefix=JSON < %t/c.json
// JSON:      "name": "helper"
// JSON:      "calls_hi": {
// JSON-NEXT:   "fx_add": 4,
// JSON-NEXT:   "fx_mul": 1,
// JSON-NEXT:   "fx_rescale": 4,
// JSON-NEXT:   "fx_sub": 1
// JSON:      "calls_lo": {
// JSON-NEXT:   "fx_add": 4,
// JSON-NEXT:   "fx_mul": 0,
// JSON-NEXT:   "fx_rescale": 4,
// JSON-NEXT:   "fx_sub": 0
// JSON:      "cycles": 48,
// JSON-NEXT: "cycles_best": 35,
// JSON-NEXT: "exact": false,
// JSON:      "name": "k"
// The instrumented build counts the same calls, one path per run:
// RUN: cc -std=c99 -DCOST_MAIN -DFX_COUNT_OPS -I%runtime %inputs/cost_unit.c %runtime/fx_runtime.c -o %t/run
// RUN: %t/run | FileCheck %s --check-prefix=COUNTS
// COUNTS: y=-1 fx_rescale=4 fx_add=4{{$}}
// COUNTS: y=1 fx_rescale=4 fx_mul=1 fx_add=4 fx_sub=1{{$}}
// Bad input: a loop without constant bounds, a file that is not there, a file that does not parse.
// RUN: %exitcode %fxscale cost %inputs/cost_hostile.c 2>&1 | FileCheck %s --check-prefix=LOOP
// LOOP: fxscale cost: error: {{.*}}cost_hostile.c:7:3: cost: a loop not in the form emitted code has
// LOOP: exit: 2
// RUN: %exitcode %fxscale cost %t/none.c 2>&1 | FileCheck %s --check-prefix=NONE
// NONE: fxscale cost: error: {{.*}}none.c: no such file
// NONE: exit: 2
// RUN: echo 'int f( {' > %t/bad.c
// RUN: %exitcode %fxscale cost %t/bad.c 2>&1 | FileCheck %s --check-prefix=PARSE
// PARSE: cost: the files do not parse as C99
// PARSE: exit: 2
// RUN: %exitcode %fxscale cost %inputs/cost_unit.c --target nowhere 2>&1 | FileCheck %s --check-prefix=TARGET
// TARGET: fxscale cost: error: --target:
// TARGET: exit: 2
