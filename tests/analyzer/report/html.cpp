// fxscale report: one self-contained HTML file, rendered by headless Chromium with no
// network; its parts are found in the rendered DOM: the values with their bars (and the
// observed range a run supplied), the findings, the diff against a baseline, the machine
// time against a frame, the series.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale analyze %s --format json -o %t/now.json --
// The baseline: the same kernel with a narrower input range (so prices moved since).
// RUN: sed -e 's/FX_RANGE(-50, 50)/FX_RANGE(-5, 5)/' %s > %t/old.cpp
// RUN: %fxscale analyze %t/old.cpp --format json -o %t/old.json --
// RUN: %fxscale emit %s -o %t/out --
// RUN: %fxscale cost %t/out/html_fx.c --format json -o %t/cost.json
// RUN: printf 'name,lo,hi\nGain::g,0.5,1.9\n' > %t/obs.csv
// RUN: printf 't,fixed minus float\n0,1e-9\n1,4e-9\n2,3e-9\n' > %t/series.csv
// RUN: %fxscale report %t/now.json --baseline %t/old.json --observed %t/obs.csv --cost %t/cost.json --frame apply_gain=0.00001 --series %t/series.csv --title "gain report" -o %t/r.html
// RUN: %render_dom %t/r.html %t/profile > %t/dom.html
// RUN: FileCheck %s < %t/dom.html
// CHECK: <title>gain report</title>
// CHECK: <section id="values">
// CHECK: <tr data-value="Gain::g">
// CHECK-SAME: [0.5, 1.9]
// CHECK-SAME: <div class="bar"><span class="word"
// CHECK-SAME: <span class="obs"
// CHECK: <tr data-value="apply_gain::u">
// CHECK: <section id="findings">
// CHECK: <tr data-finding="fx-precision-loss">
// CHECK: <section id="diff">
// CHECK: <tr data-change="price"><td>price</td><td><code>apply_gain::u</code>
// CHECK: <section id="budget">
// CHECK: <tr data-budget="apply_gain">
// CHECK-SAME: <span class="used over"
// CHECK: <section id="series">
// CHECK: <polyline data-series="fixed minus float"
//
// Bad input: a clear error at its place, exit 2, nothing written.
// RUN: printf 'name,lo,hi\nGain::g,0.5,oops\n' > %t/bad.csv
// RUN: %exitcode %fxscale report %t/now.json --observed %t/bad.csv -o %t/bad.html 2>&1 | FileCheck %s --check-prefix=CSV
// CSV: fxscale report: error: {{.*}}bad.csv:2:13: 'oops' is not a finite number
// CSV: exit: 2
// RUN: not test -e %t/bad.html
// RUN: %exitcode %fxscale report %t/now.json --cost %t/cost.json --frame nosuch=1 -o %t/bad.html 2>&1 | FileCheck %s --check-prefix=FRAME
// FRAME: --frame nosuch: no such function in {{.*}}cost.json
// FRAME: exit: 2
// RUN: head -c 200 %t/now.json > %t/cut.json
// RUN: %exitcode %fxscale report %t/cut.json -o %t/bad.html 2>&1 | FileCheck %s --check-prefix=CUT
// CUT: fxscale report: error: {{.*}}cut.json
// CUT: exit: 2
// RUN: not test -e %t/bad.html
// An observed range outside the static one is flagged; a name the analysis does not have
// and a series with no rows are errors.
// RUN: printf 'name,lo,hi\nGain::g,0.1,1.9\n' > %t/wide.csv
// RUN: %fxscale report %t/now.json --observed %t/wide.csv -o %t/wide.html
// RUN: FileCheck %s --check-prefix=WIDE < %t/wide.html
// WIDE: <tr data-value="Gain::g" class="outside">
// WIDE-SAME: outside the static range
// RUN: printf 'name,lo,hi\nGain::gg,0.5,1.9\n' > %t/typo.csv
// RUN: %exitcode %fxscale report %t/now.json --observed %t/typo.csv -o %t/bad.html 2>&1 | FileCheck %s --check-prefix=NAME
// NAME: fxscale report: error: {{.*}}typo.csv: no value named 'Gain::gg' in {{.*}}now.json
// NAME: exit: 2
// RUN: printf 't,e\n' > %t/empty.csv
// RUN: %exitcode %fxscale report %t/now.json --series %t/empty.csv -o %t/bad.html 2>&1 | FileCheck %s --check-prefix=EMPTY
// EMPTY: empty.csv:2:1: a header and no rows
// EMPTY: exit: 2
// RUN: not test -e %t/bad.html
#include "fx/annotate.h"
struct Gain {
  double g FX_RANGE(0.25, 2.0);
};
FX_KERNEL double apply_gain(const Gain &k, double u FX_RANGE(-50, 50)) {
  double y = k.g * u;
  return y + 1e-7 * u;
}
