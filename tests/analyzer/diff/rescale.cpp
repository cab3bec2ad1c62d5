// Re-scaling (architecture.md): fxscale diff and analyze --baseline / --accept name exactly
// what moved, by value name and source line, and fold array cells that moved alike.
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/old.json --
// Same sources again: no change, exit 0.
// RUN: %exitcode %fxscale diff %t/old.json %t/old.json | FileCheck %s --check-prefix=SAME
// SAME: no change: {{[0-9]+}} values and {{1 finding|[0-9]+ findings}} as before
// SAME: exit: 0
// Lines added above every kernel move nothing: names and findings are followed.
// RUN: sed -e '1i // a comment line' -e '1i // and another' %s > %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/shifted.json --
// RUN: %exitcode %fxscale diff %t/old.json %t/shifted.json | FileCheck %s --check-prefix=SAME
// Widen one input range: the gain's price and what it feeds move, nothing else.
// RUN: sed -e 's/FX_RANGE(-4, 4)/FX_RANGE(-16, 16)/' %s > %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/new.json --
// RUN: %exitcode %fxscale diff %t/old.json %t/new.json | FileCheck %s --check-prefix=WIDE
// WIDE: prices moved (8 values):
// WIDE-NEXT: k.cpp:[[#]]: Filter::y[...] (4 cells): 2^-29 -> 2^-27
// WIDE-NEXT: k.cpp:[[#]]: step::g: 2^-28 -> 2^-26
// WIDE-NEXT: k.cpp:[[#]]: step::gain: 2^-28 -> 2^-26
// WIDE-NEXT: k.cpp:[[#]]: step::return: 2^-28 -> 2^-26
// WIDE-NEXT: k.cpp:[[#]]: step::sum: 2^-30 -> 2^-28
// WIDE-NEXT: ranges grown (8 values):
// WIDE-NEXT: k.cpp:[[#]]: Filter::y[...] (4 cells): [-2.25, 2.25] -> [-8.25, 8.25]
// WIDE-NOT: step::u
// WIDE: error bounds worse (8 values):
// WIDE-NOT: step::u
// WIDE: findings new (1):
// WIDE-NEXT: k.cpp:[[#]]:{{[0-9]+}}: warning: the right operand of '+' loses 5 bits to alignment
// WIDE: findings changed (1):
// WIDE-NEXT: k.cpp:[[#]]:{{[0-9]+}}: warning: the right operand of '+' loses 26 bits to alignment (price 2^-52 -> 2^-26)
// WIDE-NEXT: was: warning: the right operand of '+' loses 26 bits to alignment (price 2^-54 -> 2^-28)
// WIDE: summary: 8 prices moved, 8 ranges grown, 8 error bounds worse, 1 finding new, 1 finding changed
// WIDE: exit: 1
// The other way: ranges shrunk, and the error bounds that got better are listed too (they
// were counted in the summary only), after what moved; a better bound is not a move.
// RUN: %exitcode %fxscale diff %t/new.json %t/old.json | FileCheck %s --check-prefix=BACK
// BACK: ranges shrunk (8 values):
// BACK: error bounds better (8 values):
// BACK-NEXT: k.cpp:[[#]]: Filter::y[...] (4 cells):
// BACK: summary: 8 prices moved, 8 ranges shrunk, 1 finding gone, 1 finding changed, 8 error bounds better
// RUN: not %fxscale diff %t/new.json %t/old.json --format json | FileCheck %s --check-prefix=BACKJSON
// BACKJSON: "better": [
// BACKJSON-NEXT: {
// BACKJSON-NEXT: "error_now":
// BACKJSON: "kind": "error-better",
// BACKJSON: "error-better": 8,
// A range moved, grown at one end and shrunk at the other, is its own kind (it was listed as
// grown): u's gain [-4, 4] -> [-2, 6].
// RUN: sed -e 's/FX_RANGE(-4, 4)/FX_RANGE(-2, 6)/' %s > %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/moved.json --
// RUN: %exitcode %fxscale diff %t/old.json %t/moved.json | FileCheck %s --check-prefix=SHIFTED
// SHIFTED: ranges moved (1 value):
// SHIFTED-NEXT: k.cpp:[[#]]: step::g: [-4, 4] -> [-2, 6]
// SHIFTED: summary: 7 ranges grown, 1 range moved, 7 error bounds worse, 1 finding changed
// JSON entries name the value and what changed.
// RUN: not %fxscale diff %t/old.json %t/new.json --format json | FileCheck %s --check-prefix=JSON
// JSON: "changes": [
// JSON: "kind": "price",
// JSON-NEXT: "line": {{[0-9]+}},
// JSON-NEXT: "name": "Filter::y[0]",
// JSON-NEXT: "now": "2^-27",
// JSON-NEXT: "price_now": 7.4505805969238281e-09,
// JSON-NEXT: "price_was": 1.862645149230957e-09,
// JSON-NEXT: "was": "2^-29"
// JSON: "summary": {
// JSON: "price": 8,
//
// analyze --baseline: the same comparison against an accepted run; exit 1 while it differs.
// RUN: cp %s %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json --accept -- 2>/dev/null | FileCheck %s --check-prefix=ACCEPT
// ACCEPT: fxscale: accepted this run as the baseline {{.*}}base.json (new)
// ACCEPT: exit: 0
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json -- 2>/dev/null | FileCheck %s --check-prefix=SAME
// RUN: sed -e 's/FX_RANGE(-4, 4)/FX_RANGE(-16, 16)/' %s > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json -- 2>/dev/null | FileCheck %s --check-prefix=MOVED
// MOVED: fxscale diff: {{.*}}base.json -> this run
// MOVED: prices moved (8 values):
// MOVED: exit: 1
// The report format does not matter to the comparison; -o gets the report, stdout the diff.
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json --format sarif -o %t/run.sarif -- | FileCheck %s --check-prefix=MOVED
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json --accept -- 2>/dev/null | FileCheck %s --check-prefix=REACCEPT
// REACCEPT: fxscale: accepted this run as the baseline {{.*}}base.json (26 changes)
// REACCEPT: exit: 0
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json -- 2>/dev/null | FileCheck %s --check-prefix=SAME
#include "fx/annotate.h"

struct Filter {
  double y[4] FX_RANGE(-12, 12);
};

FX_KERNEL double step(Filter &f, double u FX_RANGE(-1, 1), double g FX_RANGE(-4, 4)) {
  double gain = g * u;
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    f.y[i] = 0.5 * gain + 0.25 * u;
    sum = sum + f.y[i] * 0.125;
  }
  return gain + 1e-7 * sum;
}
