// `m op= x` with an int m and a real x is computed in double and truncated, as C++ does:
// m = (int)(m op x). It was emitted as an integer operation on the raw fixed-point operand
// (m *= 2.5 multiplied by 2.5's raw word, 1342177280, and overflowed; m /= 0.5 divided by 0.5
// truncated to 0), while analyze stated ranges of the real computation, with exit 0.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze %t/k.cpp --format table -- 2>/dev/null | FileCheck %s
// CHECK: | `cadd::return` | [-8, 8] |
// CHECK: | `cdiv::return` | [-10, 10] |
// CHECK: | `cmul::return` | [-12, 12] |
// RUN: %exitcode %fxscale verify %t/k.cpp --trials 500 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY-DAG: | `cmul` | 500 | 500 | 0 |
// VERIFY-DAG: | `cdiv` | 500 | 500 | 0 |
// VERIFY-DAG: | `cadd` | 500 | 500 | 0 |
// VERIFY-DAG: | `csub` | 500 | 500 | 0 |
// VERIFY: verify: clean
// Either side of an integer, where the truncation of n + x decides: the two codes may differ
// by 1 there, the bound.
// RUN: %exitcode %fxscale verify %t/k.cpp --kernels cadd --inputs %t/edge.csv -- 2>&1 | FileCheck %s --check-prefix=EDGE
// EDGE: | `cadd` | 4 | 4 | 0 | 1 (`cadd::return`) |
// EDGE: verify: clean
// The emitted code truncates a real product (no raw constant in an integer operation):
// RUN: %fxscale emit %t/k.cpp -o %t/out -- > %t/emit.log 2>&1
// RUN: FileCheck %s --check-prefix=EMIT < %t/out/k_fx.c
// EMIT-LABEL: int32_t cmul(
// EMIT-NOT: m * INT32_C(1342177280)
// EMIT: return

//--- k.cpp
#include "fx/annotate.h"
FX_KERNEL FX_RANGE(-20.0, 20.0) double cmul(int n FX_RANGE(-5, 5)) { int m = n; m *= 2.5; return m; }
FX_KERNEL FX_RANGE(-20.0, 20.0) double cdiv(int n FX_RANGE(-5, 5)) { int m = n; m /= 0.5; return m; }
FX_KERNEL FX_RANGE(-20.0, 20.0) double cadd(double x FX_RANGE(-3.0, 3.0), int n FX_RANGE(-5, 5)) { int m = n; m += x; return m; }
FX_KERNEL FX_RANGE(-20.0, 20.0) double csub(double x FX_RANGE(-3.0, 3.0), int n FX_RANGE(-5, 5)) { int m = n; m -= x; return m; }
//--- edge.csv
kernel,cadd::x,cadd::n
cadd,0.99999999999,2
cadd,-0.99999999999,2
cadd,1.00000000001,-3
cadd,2.9999999999,1
