// fx-precision-loss, its whole life in one place (docs/findings/fx-precision-loss.md):
// an addend shifted right to the result's price loses low bits, as the plan's alignment
// says (scale::Align, read by check/Check.cpp). A warning: exit 0, 1 under --werror; JSON
// and SARIF carry the ID; an fx-allow comment with a reason suppresses it, listed with the
// reason and no longer counted. Its twin, a sum of like terms, is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES -implicit-check-not='{{warning|error}}:'
// FIRES: fires.cpp:3:16: warning: the right operand of '+' loses 9 bits to alignment (price 2^-30 -> 2^-21), adding up to 2.38e-07 of error [fx-precision-loss]
// FIRES: fires.cpp:3:16: note: 'small' has range [-1, 1] at price 2^-30
// FIRES: fires.cpp:3:14: note: the result's range [-1001, 1001] needs the coarser price 2^-21
// FIRES: fires.cpp:6:14: warning: the left operand of '-' loses 9 bits to alignment (price 2^-30 -> 2^-21), adding up to 2.38e-07 of error [fx-precision-loss]
// FIRES: exit: 0
// emit writes the code and lists the warnings it was written with (it said only "wrote").
// RUN: %exitcode %fxscale emit %t/fires.cpp -o %t/gen -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: fires.cpp:3:16: warning: the right operand of '+' loses 9 bits to alignment
// EMIT: fxscale: wrote 7 files to {{.*}}gen (with 2 warning(s), listed above)
// EMIT: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=WERROR
// WERROR: exit: 1
// RUN: %fxscale analyze --format sarif %t/fires.cpp -- | FileCheck %s --check-prefix=SARIF
// SARIF: "ruleId": "fx-precision-loss"
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='[fx-precision-loss]'
// QUIET: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED -implicit-check-not='warning:'
// ALLOWED: 1 finding suppressed in the source
// ALLOWED: exit: 0
// RUN: %fxscale analyze --format json %t/allowed.cpp -- | FileCheck %s --check-prefix=JSON
// JSON: "id": "fx-precision-loss",
// JSON-NEXT: "justification": "small is below the sensor's noise",
//--- fires.cpp
#include "fx/annotate.h"
FX_KERNEL double mix(double big FX_RANGE(-1000, 1000), double small FX_RANGE(-1, 1)) {
  return big + small;
}
FX_KERNEL double sub(double big FX_RANGE(-1000, 1000), double small FX_RANGE(-1, 1)) {
  double d = small - big;
  return d;
}
//--- quiet.cpp
#include "fx/annotate.h"
// one bit to the sum's carry: the price a sum of two like terms needs, not a loss to report
FX_KERNEL double same(double a FX_RANGE(-1, 1), double b FX_RANGE(-1, 1)) { return a + b; }
//--- allowed.cpp
#include "fx/annotate.h"
FX_KERNEL double mix(double big FX_RANGE(-1000, 1000), double small FX_RANGE(-1, 1)) {
  return big + small; // fx-allow(fx-precision-loss): small is below the sensor's noise
}
