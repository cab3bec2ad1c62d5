// Clang keeps every fx annotation with its evaluated constant-expression arguments, on
// struct fields (array fields too), parameters, locals and functions.
// RUN: %clangxx -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I%fx_include -Xclang -ast-dump %s | FileCheck %s
#include "fx/annotate.h"

struct State {
  double p[4][4] FX_RANGE(-1.0, 1.0);
  double g FX_PRICE(0.05 / 3600 * 3.14159265358979323846 / 180);
};
// CHECK-LABEL: FieldDecl {{.*}} p 'double[4][4]'
// CHECK-NEXT: AnnotateAttr {{.*}} "fx.range"
// CHECK-NEXT: ConstantExpr {{.*}} 'double'
// CHECK-NEXT: value: Float -1.000000e+00
// CHECK: ConstantExpr {{.*}} 'double'
// CHECK-NEXT: value: Float 1.000000e+00
// CHECK-LABEL: FieldDecl {{.*}} g 'double'
// CHECK-NEXT: AnnotateAttr {{.*}} "fx.price"
// CHECK-NEXT: ConstantExpr {{.*}} 'double'
// CHECK-NEXT: value: Float 2.424068e-07

FX_KERNEL FX_RANGE(0, 2) double kernel(State &s, double x FX_RANGE(20.0 / 60 * 3.14159265358979323846 / 180, 1)) {
  double y FX_RANGE(-3, 3) = fx::range(x * s.p[0][0], -1, 1);
  return y + s.g;
}
// CHECK-LABEL: FunctionDecl {{.*}} kernel 'double (State &, double)'
// CHECK: ParmVarDecl {{.*}} x 'double'
// CHECK-NEXT: AnnotateAttr {{.*}} "fx.range"
// CHECK-NEXT: ConstantExpr
// CHECK-NEXT: value: Float 5.817764e-03
// CHECK: VarDecl {{.*}} y 'double' cinit
// CHECK: CallExpr {{.*}} 'double'
// CHECK: DeclRefExpr {{.*}} 'range'
// CHECK: AnnotateAttr {{.*}} "fx.range"
// CHECK-NEXT: ConstantExpr {{.*}} 'int'
// CHECK-NEXT: value: Int -3
// CHECK: AnnotateAttr {{.*}} "fx.kernel"
// CHECK-NEXT: AnnotateAttr {{.*}} "fx.range"
// CHECK-NEXT: ConstantExpr {{.*}} 'int'
// CHECK-NEXT: value: Int 0
