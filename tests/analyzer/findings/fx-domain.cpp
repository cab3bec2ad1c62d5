// fx-domain, its whole life in one place (docs/findings/fx-domain.md): every operation the
// Findings.def line names, out of its domain in exact arithmetic (range/InterpExpr.cpp,
// range/Interp.cpp) or only in fixed point (the roundoff stage's transfer and check: a log
// whose quantised argument can be 0, an index that rounding can move, a divisor whose
// quantised value can be 0). An error: exit 1,
// emit refuses and writes nothing, and fx-allow cannot suppress it. Its twin, every
// operation bounded inside its domain, is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:5:18: error: divisor range [-1, 1] contains zero [fx-domain]
// FIRES: fires.cpp:6:14: error: sqrt of a range reaching below zero [-1, 1] [fx-domain]
// FIRES: fires.cpp:7:14: error: cos of an argument range [-10, 10] reaching 8 rad: the runtime's exact range reduction holds below 8 rad
// FIRES: fires.cpp:8:14: error: asin of an argument range [-2, 2] reaching outside [-1, 1]: clamp it first
// FIRES: fires.cpp:9:14: error: atan2 of a box containing (0, 0): y [-1, 1], x [-1, 1]
// FIRES: fires.cpp:10:14: error: log of an argument range [0, 2] reaching zero or below [fx-domain]
// FIRES: fires.cpp:11:14: error: exp of an argument range [-100, 100] reaching 88: its result leaves every word [fx-domain]
// FIRES: fires.cpp:13:19: error: array index may be out of bounds: its range [-8, 12] exceeds [0, 3] [fx-domain]
// FIRES: fires.cpp:14:33: error: the array index's fixed-point value can differ from the exact one by up to 1 (it is truncated from a rounded real): the emitted code may use another element [fx-domain]
// FIRES: fires.cpp:15:15: error: log of an argument whose fixed-point value can reach zero (range [1e-12, 1], its fixed-point values [0, 1]): bound it further from 0 [fx-domain]
// FIRES: fires.cpp:16:21: error: the divisor's range [1e-12, 1] excludes zero, but at its price 2^-30 its fixed-point value can be zero [0, 1] [fx-domain]
// FIRES: exit: 1
// RUN: %exitcode %fxscale emit -o %t/gen %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: emit refuses to write code
// EMIT: exit: 1
// RUN: test ! -e %t/gen/fires_fx.c
// RUN: %exitcode %fxscale analyze %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED
// ALLOWED-DAG: allowed.cpp:3:20: error: fx-allow(fx-domain) cannot suppress an error-level finding
// ALLOWED-DAG: allowed.cpp:3:12: error: divisor range [-1, 1] contains zero [fx-domain]
// ALLOWED: exit: 1
// RUN: %exitcode %fxscale analyze %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='[fx-domain]'
// QUIET: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double f(double x FX_RANGE(-1, 1), double big FX_RANGE(-10, 10), const double (&t)[4] FX_RANGE(0, 1),
                   double y FX_RANGE(0, 0.99), double w FX_RANGE(1e-12, 1)) {
  double q = 1.0 / x;
  double s = std::sqrt(x);
  double c = std::cos(big);
  double a = std::asin(2.0 * x);
  double g = std::atan2(x, x);
  double l = std::log(x + 1.0);
  double e = std::exp(big * 10.0);
  int i = (int)(big);
  double ti = t[i + 2];
  double tm = t[(int)(y * 10.0) / 3];
  double lw = std::log(w);
  double dw = 1.0 / w;
  return 0.0 * (q + s + c + a + g + l + e + ti + tm + lw + dw);
}
//--- quiet.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double f(double x FX_RANGE(0.5, 1), double big FX_RANGE(-3, 3), const double (&t)[4] FX_RANGE(0, 1),
                   int k FX_RANGE(0, 3)) {
  double q = 1.0 / x;
  double s = std::sqrt(x);
  double c = std::cos(big);
  double a = std::asin(0.5 * x);
  double g = std::atan2(x, big);
  double l = std::log(x + 1.0);
  double e = std::exp(big);
  return q + s + c + a + g + l + e + t[k];
}
//--- allowed.cpp
#include "fx/annotate.h"
FX_KERNEL double ratio(double a FX_RANGE(-1, 1), double b FX_RANGE(-1, 1)) {
  return a / b; // fx-allow(fx-domain): b is never 0 in flight
}
