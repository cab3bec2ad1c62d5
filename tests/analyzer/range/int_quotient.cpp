// An integer quotient whose divisor is made from a rounded real: the fixed-point code's
// divisor may be another integer. Its bound is the spread between the fixed operands'
// quotients and the exact range (it was infinite, and a real computed from it then had the
// bound 0: 0 times an infinite error made NaN, read as exact). A divisor that rounding can
// make 0 is fx-domain.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze %t/q.cpp --format table -- 2>/dev/null | FileCheck %s
// CHECK: | `iq::return` | [0, 26.5] | proven | {{.*}} | 14.5000{{[0-9]*}} | interval |
// Inputs where 3 y rounds across an integer (y just below 4/3 and 5/3): the two codes' q differ.
// RUN: %exitcode %fxscale verify %t/q.cpp --inputs %t/q.csv -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: | `iq` | 4 | 4 | 0 |
// VERIFY: verify: clean
// RUN: %exitcode %fxscale analyze %t/zero.cpp -- 2>&1 | FileCheck %s --check-prefix=ZERO
// ZERO: zero.cpp:3:33: error: the integer divisor's range [1, 9] excludes zero, but it is made from a rounded real and the fixed-point code's integer can differ from it by 1: it can be zero [0, 10] [fx-domain]
// ZERO: exit: 1

//--- q.cpp
#include "fx/annotate.h"
FX_KERNEL double iq(double x FX_RANGE(0, 10), double y FX_RANGE(1, 3)) {
  int n = (int)(x * 10.0);
  int m = (int)(y * 3.0);
  int q = n / m;
  return q * 0.5 + x;
}
//--- q.csv
kernel,iq::x,iq::y
iq,10,1.3333333333
iq,10,1.33333333335
iq,9.99,2.3333333333
iq,10,1.6666666666
//--- zero.cpp
#include "fx/annotate.h"
FX_KERNEL int iz(double x FX_RANGE(0, 10), double y FX_RANGE(0.3333333334, 3)) {
  return (int)(x * 10.0) / (int)(y * 3.0);
}
