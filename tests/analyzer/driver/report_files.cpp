// A report's -o (analyze, diff, cost, report) replaces only a report fxscale wrote, or an empty
// file: anyone else's file at that path is an error naming it, and stays as it was.
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp
// Someone's files, where a report would go:
// RUN: echo precious > %t/notes.json && echo '{"tool": "other"}' > %t/other.json && echo '<!DOCTYPE html><p>mine' > %t/page.html
// RUN: echo 'my notes' > %t/notes.txt && echo '| value | mine |' > %t/table.md
// RUN: %exitcode %fxscale analyze %t/k.cpp --format=json -o %t/notes.json -- 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: %exitcode %fxscale analyze %t/k.cpp --format=sarif -o %t/other.json -- 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: %exitcode %fxscale analyze %t/k.cpp --format=table -o %t/table.md -- 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: grep -qx precious %t/notes.json && grep -qx '{"tool": "other"}' %t/other.json && grep -qx '| value | mine |' %t/table.md
// FOREIGN: fxscale: '{{.*}}' exists and is not a report fxscale wrote; fxscale replaces only its own reports: move it away or pick another -o (nothing was written)
// FOREIGN: exit: 2
// RUN: %fxscale analyze %t/k.cpp --format=json -o %t/a.json --
// RUN: %exitcode %fxscale report %t/a.json -o %t/page.html 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: %exitcode %fxscale diff %t/a.json %t/a.json -o %t/notes.txt 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: grep -qx '<!DOCTYPE html><p>mine' %t/page.html && grep -qx 'my notes' %t/notes.txt
// RUN: %fxscale emit %t/k.cpp -o %t/gen -- > %t/emit.log
// RUN: %exitcode %fxscale cost %t/gen/k_fx.c -o %t/notes.txt 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: grep -qx 'my notes' %t/notes.txt
//
// Each kind of report is replaced by the next run's (each run writes it twice):
// RUN: %fxscale analyze %t/k.cpp --format=json -o %t/a.json -- && grep -q '"tool": "fxscale"' %t/a.json
// RUN: %fxscale analyze %t/k.cpp --format=sarif -o %t/a.sarif -- && %fxscale analyze %t/k.cpp --format=sarif -o %t/a.sarif --
// RUN: %fxscale analyze %t/k.cpp --format=table -o %t/a.md -- && %fxscale analyze %t/k.cpp --format=table -o %t/a.md --
// RUN: %fxscale report %t/a.json -o %t/a.html && %fxscale report %t/a.json -o %t/a.html && FileCheck %s --check-prefix=HTML < %t/a.html
// HTML: <meta name="generator" content="fxscale {{[0-9.]+}}">
// RUN: %fxscale diff %t/a.json %t/a.json -o %t/d.txt && %fxscale diff %t/a.json %t/a.json -o %t/d.txt
// RUN: %fxscale diff %t/a.json %t/a.json --format json -o %t/d.json && %fxscale diff %t/a.json %t/a.json --format json -o %t/d.json
// RUN: %fxscale cost %t/gen/k_fx.c -o %t/c.txt && %fxscale cost %t/gen/k_fx.c -o %t/c.txt
// RUN: %fxscale cost %t/gen/k_fx.c --format json -o %t/c.json && %fxscale cost %t/gen/k_fx.c --format json -o %t/c.json
// RUN: FileCheck %s --check-prefix=COST < %t/c.json
// COST: "tool": "fxscale"
// cost's JSON of 0.16.0, before it named its tool, is cost's too:
// RUN: echo '{"cycles_per_op": {}, "functions": [], "target": "malachite3"}' > %t/old_cost.json
// RUN: %fxscale cost %t/gen/k_fx.c --format json -o %t/old_cost.json && grep -q '"tool": "fxscale"' %t/old_cost.json
// An empty file holds nothing to lose:
// RUN: : > %t/empty.json && %fxscale analyze %t/k.cpp --format=json -o %t/empty.json -- && grep -q '"tool": "fxscale"' %t/empty.json
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * x; }
