// A reference bound to, or a whole copy of, a place whose index can name several places
// (kC[i], s.p[i]) is fx-unsupported at that place. Before, the analysis of the kernel
// stopped there without a finding: analyze reported no value with exit 0, and emit wrote a
// call of a helper it never defined, the table truncated to integers (a newcomer's trial).
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/row.cpp -- 2>&1 | FileCheck %s --check-prefix=ROW
// ROW: row.cpp:4:89: error: the reference parameter 'c' of 'lin' is bound to a place whose index can name 2 places: a reference binds one (pass an element chosen by a constant index, or branch on the index and call once per row) [fx-unsupported]
// ROW: exit: 2
// RUN: %exitcode %fxscale emit %t/row.cpp -o %t/out -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: exit: 2
// RUN: not test -e %t/out
// RUN: %exitcode %fxscale analyze %t/copy.cpp -- 2>&1 | FileCheck %s --check-prefix=COPY
// COPY: copy.cpp:4:57: error: a copy of a whole struct or array whose index can name several places: a copy names one (index it by a constant, or branch on the index) [fx-unsupported]
// COPY: exit: 2
// A constant index, and a branch per row, are the subset's:
// RUN: %exitcode %fxscale verify %t/rows.cpp --trials 300 -- 2>&1 | FileCheck %s --check-prefix=ROWS
// ROWS: verify: clean

//--- row.cpp
#include "fx/annotate.h"
static const double kC[2][2] = {{1.0, 0.125}, {0.75, 0.5}};
static double lin(const double (&c)[2], double t) { return c[0] + c[1] * t; }
FX_KERNEL double r5(double x FX_RANGE(-1.0, 1.0), int i FX_RANGE(0, 1)) { return lin(kC[i], x); }
//--- copy.cpp
#include "fx/annotate.h"
struct P { double a FX_RANGE(-1, 1); double b FX_RANGE(-1, 1); };
struct S { P p[2]; };
FX_KERNEL double k(S &s, int i FX_RANGE(0, 1)) { P q; q = s.p[i]; return q.a + q.b; }
//--- rows.cpp
#include "fx/annotate.h"
static const double kC[2][2] = {{1.0, 0.125}, {0.75, 0.5}};
static double lin(const double (&c)[2], double t) { return c[0] + c[1] * t; }
FX_KERNEL double r6(double x FX_RANGE(-1.0, 1.0), int i FX_RANGE(0, 1)) { return i == 0 ? lin(kC[0], x) : lin(kC[1], x); }
