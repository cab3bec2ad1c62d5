// Per-site suppression in the source: `fx-allow(ID): reason` on the finding's line, or alone
// on the line above. A suppressed finding is counted in the text report, listed with its
// reason in JSON and SARIF, and no longer counts for the exit status (--werror); what it
// cannot do is an error at the comment.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %exitcode %fxscale analyze %s --werror -- 2>&1 | FileCheck %s --check-prefix=TEXT
// TEXT-NOT: warning: {{.*}}fx-precision-loss
// TEXT: fxscale: 2 findings suppressed in the source (fx-allow; --format json or sarif lists them with their reasons)
// TEXT: exit: 0
// RUN: %fxscale analyze %s --format json -o %t/r.json -- && FileCheck %s --check-prefix=JSON < %t/r.json
// JSON:      "id": "fx-precision-loss",
// JSON:      "justification": "the small term is below the sensor's noise",
// JSON:      "suppressed": true
// JSON:      "justification": "a separate line above the statement",
// JSON:      "suppressed": true
// JSON:      "suppressed": 2,
// JSON-NEXT: "warnings": 0,
// RUN: %fxscale analyze %s --format sarif -o %t/r.sarif -- && FileCheck %s --check-prefix=SARIF < %t/r.sarif
// SARIF:      "suppressions": [
// SARIF-NEXT:   {
// SARIF-NEXT:     "justification": "the small term is below the sensor's noise",
// SARIF-NEXT:     "kind": "inSource"
//
// What cannot be suppressed: an unknown ID, no reason, an error-level finding; an fx-allow
// that suppresses nothing is a warning.
// RUN: sed -e 's|// fx-allow(fx-precision-loss): the small|// fx-allow(fx-precison-loss): the small|' %s > %t/typo.cpp
// RUN: %exitcode %fxscale analyze %t/typo.cpp -- 2>&1 | FileCheck %s --check-prefix=TYPO
// A malformed fx-allow is a malformed annotation: exit 2, and only the input's errors shown.
// TYPO: typo.cpp:[[#]]:{{[0-9]+}}: error: fx-allow(fx-precison-loss): no such finding (fxscale's findings: fx-precision-loss
// TYPO-NOT: warning:
// TYPO: exit: 2
// RUN: sed -e 's|// fx-allow(fx-precision-loss): the small term is below the sensor.s noise|// fx-allow(fx-precision-loss)|' %s > %t/noreason.cpp
// RUN: %exitcode %fxscale analyze %t/noreason.cpp -- 2>&1 | FileCheck %s --check-prefix=REASON
// REASON: error: fx-allow(fx-precision-loss) needs a reason
// REASON: exit: 2
// RUN: sed -e 's|return y;|return y / b; // fx-allow(fx-domain): hoping|' %s > %t/err.cpp
// RUN: %exitcode %fxscale analyze %t/err.cpp -- 2>&1 | FileCheck %s --check-prefix=ERR
// ERR-DAG: error: fx-allow(fx-domain) cannot suppress an error-level finding
// ERR-DAG: error: {{.*}}[fx-domain]
// ERR: exit: 1
// RUN: sed -e 's|double y = a + 1e-6 \* b;|double y = a;|' %s > %t/unused.cpp
// RUN: %exitcode %fxscale analyze %t/unused.cpp -- 2>&1 | FileCheck %s --check-prefix=UNUSED
// UNUSED: warning: fx-allow(fx-precision-loss) suppresses nothing: no fx-precision-loss finding on line
#include "fx/annotate.h"
FX_KERNEL double mix(double a FX_RANGE(-100, 100), double b FX_RANGE(-1, 1)) {
  double y = a + 1e-6 * b; // fx-allow(fx-precision-loss): the small term is below the sensor's noise
  // fx-allow(fx-precision-loss): a separate line above the statement
  y = y + 1e-7 * b;
  return y;
}
