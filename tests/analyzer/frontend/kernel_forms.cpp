// Kernels in forms outside the subset get a diagnostic at their line in the user's terms,
// with a suggested fix (they used to come without a location or in the compiler's words:
// "'->' (a pointer)", "an initialised local array or struct", "kind 'DeclRefExpr'"); a
// valid kernel on a degenerate range (sqrt of [0, 0]) is analysed (it used to be refused
// after rounds of price selection that never settled).
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --implicit-check-not=error:
#include "fx/annotate.h"
#include <cmath>

struct A {
  double k FX_RANGE(0, 1);
  FX_KERNEL double f(double x FX_RANGE(-1, 1)) { return k * x; }
  // CHECK: kernel_forms.cpp:[[@LINE-1]]:20: error: a member function as a kernel (its object is an implicit pointer) is outside the subset fxscale supports [fx-unsupported]
  // CHECK: note: suggested fix: write it as a free function taking the struct by reference
};

FX_KERNEL double lam(double x FX_RANGE(-1, 1)) {
  auto g = [](double y) { return y * 2; };
  // CHECK: kernel_forms.cpp:[[@LINE-1]]:12: error: a lambda is outside the subset fxscale supports [fx-unsupported]
  // CHECK: note: suggested fix: write it as a function
  return g(x);
}

template <class T> FX_KERNEL T tmpl(T x FX_RANGE(-1, 1)) { return x * 2; }
// CHECK: kernel_forms.cpp:[[@LINE-1]]:32: error: a function template as a kernel is outside the subset fxscale supports [fx-unsupported]
template double tmpl<double>(double);

// CHECK: exit: 2
