// fx::assume's bad input: a relation outside its form (a non-polynomial, a bare value, an
// equality, a disjunction), a constant that is not finite (it was reported as a
// contradiction: an outsider's trial), more than one argument, and a relation no values inside the
// ranges satisfy: each an fx-annotation error at its line, exit 2, nothing analysed.
// RUN: split-file %s %t
// RUN: %exitcode %fxscale analyze %t/form.cpp -- 2>&1 | FileCheck %s --check-prefix=FORM --implicit-check-not=error:
// RUN: %exitcode %fxscale analyze %t/contradict.cpp -o %t/out.json --format=json -- 2>&1 | FileCheck %s --check-prefix=CONTRA --implicit-check-not=error:
// RUN: not test -e %t/out.json
// RUN: %exitcode %fxscale analyze %t/ir.fxir 2>&1 | FileCheck %s --check-prefix=IR

//--- form.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double a(double x FX_RANGE(0, 1), double y FX_RANGE(0, 1)) {
  fx::assume(sqrt(x) <= y);
  // FORM: form.cpp:4:14: error: fx::assume takes comparisons (<, <=, >, >=) of polynomials (+, -, *) in the values in scope, joined by &&; `sqrt(x) <= y` is not one [fx-annotation]
  fx::assume(x);
  // FORM: form.cpp:6:14: error: fx::assume takes comparisons {{.*}}; `x` is not one [fx-annotation]
  fx::assume(x == y);
  // FORM: form.cpp:8:16: error: fx::assume takes comparisons {{.*}}; `x == y` is not one [fx-annotation]
  fx::assume(x < 1.0 || y < 1.0);
  // FORM: form.cpp:10:22: error: fx::assume takes comparisons {{.*}}; `x < 1.0 || y < 1.0` is not one [fx-annotation]
  fx::assume(x / y < 1.0);
  // FORM: form.cpp:12:16: error: fx::assume takes comparisons {{.*}}; `x / y < 1.0` is not one [fx-annotation]
  fx::assume(1.0 < 2.0);
  // FORM: form.cpp:14:18: error: fx::assume of `1.0 < 2.0`, a constant: it relates no values (remove it) [fx-annotation]
  fx::assume(x < 1e308 * 10);
  // FORM: form.cpp:16:24: error: fx::assume of `x < 1e308 * 10`: a constant in it is not finite (inf) [fx-annotation]
  return x + y;
}
// FORM: exit: 2

//--- contradict.cpp
#include "fx/annotate.h"
FX_KERNEL double a(double x FX_RANGE(0, 1), double y FX_RANGE(0, 1)) {
  fx::assume(x + y > 3.0);
  // CONTRA: contradict.cpp:3:3: error: fx::assume contradicts the ranges (and the relations stated before it): Z3 shows that no values inside them satisfy this relation [fx-annotation]
  return x + y;
}
FX_KERNEL double b(double x FX_RANGE(-1, 1), double y FX_RANGE(-1, 1)) {
  fx::assume(x * x + y * y <= 1.0);
  fx::assume(x >= 0.8 && y >= 0.8);
  // CONTRA: contradict.cpp:9:3: error: fx::assume contradicts the ranges
  return x * y;
}
// CONTRA: exit: 2

//--- ir.fxir
kernel k(x: real range(0, 1)) -> real {
  relate lt(sqrt(x), 1.0)
  return x
}
; IR: ir.fxir:2:10: error: a relation is comparisons (<, <=, >, >=) of polynomials (+, -, *) joined by &&
; IR: exit: 2
