// A baseline or lock that is missing, truncated, foreign, of other sources, of another
// version or configuration: a clear error at its place, exit 2, nothing written or replaced.
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp && cp %s %t/other.cpp
// RUN: %fxscale analyze %t/k.cpp --baseline %t/base.json --accept -- 2>/dev/null
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/missing.json -- 2>&1 | FileCheck %s --check-prefix=MISSING
// MISSING: --baseline {{.*}}missing.json: no such file (write the first one with --baseline {{.*}}missing.json --accept)
// MISSING: exit: 2
// Truncated: the place where the JSON ends; -o is not written on exit 2.
// RUN: head -c 400 %t/base.json > %t/cut.json
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/cut.json --format json -o %t/out.json -- 2>&1 | FileCheck %s --check-prefix=CUT
// RUN: not test -e %t/out.json
// CUT: error: --baseline: {{.*}}cut.json:[[#]]:[[#]]: not valid JSON: {{.*}} (a truncated or edited report?)
// CUT: exit: 2
// A value edited by hand: named, at its line.
// RUN: python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d['values'][0]['price']='fine'; json.dump(d, open(sys.argv[2], 'w'), indent=2)" %t/base.json %t/edited.json
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/edited.json -- 2>&1 | FileCheck %s --check-prefix=EDITED
// EDITED: error: --baseline: {{.*}}edited.json:[[#]]:[[#]]: value 'S::acc': "price" is missing or not a number >= 0
// EDITED: exit: 2
// Not a report at all, with --accept: refused and left as it was.
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/other.cpp --accept -- 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: cmp %t/other.cpp %s
// FOREIGN: {{.*}}other.cpp:1:1: not valid JSON
// FOREIGN: fxscale: {{.*}}other.cpp is not an fxscale report: not overwritten
// FOREIGN: exit: 2
// RUN: %fxscale analyze %t/k.cpp --format sarif -o %t/run.sarif --
// RUN: %exitcode %fxscale diff %t/base.json %t/run.sarif 2>&1 | FileCheck %s --check-prefix=SARIF
// SARIF: fxscale diff: error: {{.*}}run.sarif:[[#]]:[[#]]: not an fxscale analyze report (no "tool": "fxscale")
// SARIF: exit: 2
// Another version of fxscale, other sources, another rounding: exit 2 until accepted.
// RUN: sed -e 's/"version": "[0-9.]*"/"version": "0.1.0"/' %t/base.json > %t/old-version.json
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/old-version.json -- 2>&1 | FileCheck %s --check-prefix=VERSION
// VERSION: error: --baseline {{.*}}old-version.json: it was written by fxscale 0.1.0, this is {{[0-9.]+}}: the analysis can differ for reasons other than the sources (review with fxscale diff, then accept this run with --accept)
// VERSION: exit: 2
// RUN: %exitcode %fxscale analyze %t/other.cpp --baseline %t/base.json -- 2>&1 | FileCheck %s --check-prefix=SOURCES
// SOURCES: error: --baseline {{.*}}base.json: it is a run of other sources ({{.*}}k.cpp); this run analyses {{.*}}other.cpp
// SOURCES: exit: 2
// RUN: %exitcode %fxscale analyze %t/k.cpp --rounding truncate --baseline %t/base.json -- 2>&1 | FileCheck %s --check-prefix=ROUNDING
// ROUNDING: it was analysed for 32-bit words rounding nearest, this run for 32-bit words rounding truncate
// ROUNDING: exit: 2
// The lock file is checked the same way.
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/cut.json -- 2>&1 | FileCheck %s --check-prefix=LOCKCUT
// LOCKCUT: error: --lock: {{.*}}cut.json:[[#]]:[[#]]: not valid JSON
// LOCKCUT: exit: 2
// RUN: %exitcode %fxscale analyze %t/other.cpp --lock %t/base.json -- 2>&1 | FileCheck %s --check-prefix=LOCKSRC
// LOCKSRC: error: --lock {{.*}}base.json is a run of other sources
// LOCKSRC: exit: 2
// Usage.
// RUN: %exitcode %fxscale analyze %t/k.cpp --accept -- 2>&1 | FileCheck %s --check-prefix=USAGE1
// USAGE1: --accept needs --baseline FILE
// USAGE1: exit: 2
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/gen --baseline %t/base.json -- 2>&1 | FileCheck %s --check-prefix=USAGE2
// RUN: not test -e %t/gen
// USAGE2: --baseline and --accept apply to analyze
// USAGE2: exit: 2
// RUN: %exitcode %fxscale diff %t/base.json 2>&1 | FileCheck %s --check-prefix=USAGE3
// USAGE3: fxscale diff: needs two reports, OLD and NEW
// USAGE3: exit: 2
// RUN: %exitcode %fxscale diff %t/base.json %t/base.json --colour 2>&1 | FileCheck %s --check-prefix=USAGE4
// USAGE4: fxscale diff: unknown option '--colour'
// USAGE4: exit: 2
// The baseline itself was never touched by the failing runs.
// RUN: %exitcode %fxscale analyze %t/k.cpp --baseline %t/base.json -- 2>/dev/null | FileCheck %s --check-prefix=SAME
// SAME: no change
// SAME: exit: 0
#include "fx/annotate.h"

struct S {
  double acc FX_RANGE(-1.0, 1.0);
};
FX_KERNEL void k(S &s, double x FX_RANGE(-1e-3, 1e-3)) { s.acc = 0.5 * s.acc + x; }
