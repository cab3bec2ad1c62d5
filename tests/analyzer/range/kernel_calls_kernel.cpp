// A kernel that calls another with an argument outside the callee's annotation: the
// argument's range is the caller's, so the analysis cannot prove the callee's; the search
// for a counterexample finds one (the caller's input at its bound) and the finding is
// fx-refuted-range, an error naming the inputs, not a warning that assumes the range (the
// emitted call would saturate the argument). A call inside the annotation stays quiet.
// RUN: split-file %s %t
// RUN: %exitcode %fxscale analyze %t/outside.cpp -- 2>&1 | FileCheck %s --check-prefix=OUT
// OUT: outside.cpp:2:28: error: 'k1::x' leaves its annotation [-1, 1]: it is {{-?}}10 when k2 is called with k2::x = {{-?}}10 [fx-refuted-range]
// OUT: exit: 1
// RUN: %exitcode %fxscale analyze %t/inside.cpp -- 2>&1 | FileCheck %s --check-prefix=IN --implicit-check-not=warning: --implicit-check-not=error:
// IN: exit: 0

//--- outside.cpp
#include "fx/annotate.h"
FX_KERNEL double k1(double x FX_RANGE(-1.0, 1.0)) { return 2.0 * x; }
FX_KERNEL double k2(double x FX_RANGE(-10.0, 10.0)) { return k1(x) + 1.0; }

//--- inside.cpp
#include "fx/annotate.h"
FX_KERNEL double k1(double x FX_RANGE(-1.0, 1.0)) { return 2.0 * x; }
FX_KERNEL double k2(double x FX_RANGE(-10.0, 10.0)) { return k1(0.05 * x) + 1.0; }
