// fx-annotation, its whole life in one place (docs/findings/fx-annotation.md): a malformed
// annotation (frontend/LowerDecl.cpp, LowerExpr.cpp), an input without a range (the range
// walk's entry, range/Interp.cpp), a malformed fx-allow comment (driver/Suppress.cpp). An
// input error: exit 2, at the annotation. Its twin, well-formed annotations, is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:3:19: error: range lower bound 1 exceeds upper bound -1 [fx-annotation]
// FIRES: fires.cpp:4:20: error: annotation bound is NaN [fx-annotation]
// FIRES: fires.cpp:5:21: error: price must be positive [fx-annotation]
// FIRES: fires.cpp:8:52: error: fx::range bounds must be constant expressions [fx-annotation]
// FIRES: exit: 2
// RUN: %exitcode %fxscale analyze %t/norange.cpp -- 2>&1 | FileCheck %s --check-prefix=NORANGE
// NORANGE: norange.cpp:2:27: error: input 'k::free_input' has no range: annotate it with FX_RANGE(lo, hi) [fx-annotation]
// NORANGE: exit: 2
// RUN: %exitcode %fxscale analyze %t/badallow.cpp -- 2>&1 | FileCheck %s --check-prefix=BADALLOW
// BADALLOW: badallow.cpp:3:16: error: fx-allow(fx-no-such-id): no such finding (fxscale's findings: fx-precision-loss
// BADALLOW: exit: 2
// An annotation on something that holds no value (a struct type, a function returning void)
// was dropped without a word.
// RUN: %exitcode %fxscale analyze %t/nothing.cpp -- 2>&1 | FileCheck %s --check-prefix=NOTHING
// NOTHING: nothing.cpp:2:8: error: an annotation on the type 'Vec' (a struct holds no value of its own) applies to nothing fxscale reads
// NOTHING: nothing.cpp:3:{{[0-9]+}}: error: an annotation on the function 'set' (it returns void) applies to nothing fxscale reads
// NOTHING: exit: 2
// An integer's range with bounds that are not integers (seventh newcomer's trial: accepted,
// and the loose bounds carried into every value computed from it).
// RUN: %exitcode %fxscale analyze %t/intfrac.cpp -- 2>&1 | FileCheck %s --check-prefix=INTFRAC
// INTFRAC: intfrac.cpp:2:26: error: the integer 'f::n' has the range [0.5, 2.5], whose bounds are not integers: its values lie in [1, 2] [fx-annotation]
// INTFRAC: exit: 2
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
//--- intfrac.cpp
#include "fx/annotate.h"
FX_KERNEL double f(int n FX_RANGE(0.5, 2.5)) { return n * 0.5; }
//--- fires.cpp
#include "fx/annotate.h"
struct Bad {
  double reversed FX_RANGE(1.0, -1.0);
  double nan_bound FX_RANGE(0.0, __builtin_nan(""));
  double zero_price FX_PRICE(0.0) FX_RANGE(0.0, 1.0);
};
FX_KERNEL double k(const Bad &b, double y FX_RANGE(0, 1)) {
  return b.reversed + b.nan_bound + b.zero_price + fx::range(y, 0.0, y);
}
//--- norange.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double free_input) { return free_input; }
//--- nothing.cpp
#include "fx/annotate.h"
struct FX_RANGE(-1, 1) Vec { double a FX_RANGE(-2, 2); };
FX_KERNEL void set(Vec &v, double x FX_RANGE(-1, 1)) FX_RANGE(0, 1) { v.a = x; }
//--- quiet.cpp
#include "fx/annotate.h"
struct Good {
  double r FX_RANGE(-1.0, 1.0);
  double p FX_PRICE(0x1p-20) FX_RANGE(0.0, 1.0);
};
FX_KERNEL double k(const Good &g, double x FX_RANGE(0, 1)) { return g.r + g.p + fx::range(x, 0.0, 1.0); }
//--- badallow.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(0, 1)) {
  return x; // fx-allow(fx-no-such-id): a typo
}
