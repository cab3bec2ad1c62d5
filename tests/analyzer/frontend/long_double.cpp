// long double is not a double word (FX_WIDE on a double is): an input error at
// the declaration, or at the expression that computes in it, not a silent int32_t.
// RUN: split-file %s %t
// RUN: %exitcode %fxscale analyze %t/decl.cpp -- 2>&1 | FileCheck %s --check-prefix=DECL --implicit-check-not=error:
// RUN: %exitcode %fxscale analyze %t/cast.cpp -- 2>&1 | FileCheck %s --check-prefix=CAST --implicit-check-not=error:
// RUN: %exitcode %fxscale analyze %t/literal.cpp -- 2>&1 | FileCheck %s --check-prefix=LIT --implicit-check-not=error:
// RUN: rm -rf %t.out && %exitcode %fxscale emit %t/literal.cpp -o %t.out -- 2>&1 | FileCheck %s --check-prefix=EMIT
// RUN: not test -e %t.out
// DECL: decl.cpp:3:23: error: 'long double' (a double word is FX_WIDE on a double) is outside the subset fxscale supports [fx-unsupported]
// DECL: exit: 2
// CAST: cast.cpp:4:31: error: 'long double' arithmetic (a double word is FX_WIDE on a double) is outside the subset fxscale supports [fx-unsupported]
// CAST: exit: 2
// LIT: literal.cpp:4:9: error: 'long double' arithmetic (a double word is FX_WIDE on a double) is outside the subset fxscale supports [fx-unsupported]
// LIT: exit: 2
// EMIT: error: 'long double' arithmetic
// EMIT: exit: 2

//--- decl.cpp
#include "fx/annotate.h"

FX_KERNEL long double q(long double x FX_RANGE(-1, 1)) { return x * 0.5L; }

//--- cast.cpp
#include "fx/annotate.h"

FX_KERNEL void k(double &y FX_RANGE(-1, 1), double x FX_RANGE(-1, 1)) {
  y = (double)((long double)x * 0.5L);
}

//--- literal.cpp
#include "fx/annotate.h"

FX_KERNEL void k(double &y FX_RANGE(-1, 1), double x FX_RANGE(-1, 1)) {
  y = x * 0.5L;
}
