// fx-unsupported, its whole life in one place (docs/findings/fx-unsupported.md): a construct
// outside the subset the frontend lowers (frontend/Lower*.cpp), or a recursion the range
// walk meets (range/Interp.cpp). An input error: exit 2, at the construct, and nothing is
// emitted. Its twin, the same work in the subset (a counted for loop, a reference), is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:4:3: error: a while loop (WhileStmt) is outside the subset fxscale supports [fx-unsupported]
// FIRES: fires.cpp:7:36: error: a parameter of type 'const double *' (pass structs and arrays by reference) is outside the subset fxscale supports [fx-unsupported]
// FIRES: fires.cpp:8:23: error: 'long double' (a double word is FX_WIDE on a double) is outside the subset fxscale supports [fx-unsupported]
// FIRES: exit: 2
// RUN: %exitcode %fxscale analyze %t/rec.cpp -- 2>&1 | FileCheck %s --check-prefix=REC
// REC: rec.cpp:2:41: error: recursive call of 'twice' is outside the subset fxscale supports [fx-unsupported]
// REC: exit: 2
// RUN: %exitcode %fxscale emit -o %t/gen %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: exit: 2
// RUN: test ! -e %t/gen/fires_fx.c
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
FX_KERNEL double loop(double x FX_RANGE(-1, 1), int n FX_RANGE(0, 10)) {
  double s = 0;
  while (n > 0) { s += x; n--; }
  return s;
}
FX_KERNEL double ptr(const double *p FX_RANGE(-1, 1)) { return *p; }
FX_KERNEL long double wide(long double x FX_RANGE(-1, 1)) { return x * 2; }
//--- rec.cpp
#include "fx/annotate.h"
double twice(double x) { return x > 0 ? twice(x - 1) : x; }
FX_KERNEL double rec(double x FX_RANGE(-1, 1)) { return twice(x); }
//--- quiet.cpp
#include "fx/annotate.h"
FX_KERNEL double loop(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 0; i < 10; ++i) s += x;
  return s;
}
FX_KERNEL double ref(const double &p FX_RANGE(-1, 1)) { return p; }
