// One output unit per source file: two sources whose names give one unit (a-b.cpp, a_b.cpp)
// would be merged into one a_b_fx.c; emit refuses (exit 2) and writes nothing. One file under
// two spellings is one file.
// RUN: split-file %s %t
// RUN: rm -rf %t.out && %exitcode %fxscale emit %t/a-b.cpp %t/a_b.cpp -o %t.out -- 2>&1 | FileCheck %s --check-prefix=CLASH
// CLASH: error: emit: '{{.*}}a_b.cpp' and '{{.*}}a-b.cpp' would both be written as a_b_fx.c (one output unit per source file) [fx-unsupported]
// CLASH-NOT: error:
// CLASH: exit: 2
// RUN: not test -e %t.out
// RUN: cd %t && rm -rf %t.same && %exitcode %fxscale emit ./a-b.cpp %t/a-b.cpp -o %t.same -- 2>&1 | FileCheck %s --check-prefix=SAME
// SAME: wrote {{[0-9]+}} files
// SAME: exit: 0
// The table format's findings (which set the exit status) go to stderr.
// RUN: %exitcode %fxscale analyze %t/domain.cpp --format table -- 2>%t.err >%t.table; FileCheck %s --check-prefix=TABLE < %t.err
// TABLE: domain.cpp:4:14: error: divisor range [-1, 1] contains zero [fx-domain]
// RUN: FileCheck %s --check-prefix=TABLEOUT < %t.table
// TABLEOUT: | value | range |
// TABLEOUT: exit: 1

//--- a-b.cpp
#include "fx/annotate.h"
FX_KERNEL double ab1(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * x; }

//--- a_b.cpp
#include "fx/annotate.h"
FX_KERNEL double ab2(double x FX_RANGE(-1.0, 1.0)) { return 0.25 * x; }

//--- domain.cpp
#include "fx/annotate.h"
// a divisor whose range holds zero
FX_KERNEL double q(double x FX_RANGE(-1.0, 1.0)) {
  return 1.0 / x;
}
