// SARIF is written on exit 2 too (an input error: here a malformed annotation), with the
// errors as results, so code-scanning tools show them; JSON and text write no report then.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %exitcode %fxscale analyze %s --format sarif -o %t/run.sarif -- 2>&1 | FileCheck %s --check-prefix=EXIT
// EXIT: error: {{.*}}[fx-annotation]
// EXIT: exit: 2
// RUN: python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['runs'][0]['results']; print([(x['ruleId'], x['level'], x['locations'][0]['physicalLocation']['region']['startLine']) for x in r])" %t/run.sarif | FileCheck %s --check-prefix=SARIF
// SARIF: [('fx-annotation', 'error', 16)]
// RUN: %exitcode %fxscale analyze %s --format json -o %t/run.json -- 2>/dev/null | FileCheck %s --check-prefix=EXIT2
// RUN: not test -e %t/run.json
// EXIT2: exit: 2
#include "fx/annotate.h"

FX_KERNEL double k(double a FX_RANGE(-1, 1)) {
  // the bounds are swapped
  double b FX_RANGE(2, 1) = a;
  return b;
}
