// A helper's reference parameter is emitted once (a pointer) and read for every call, so the
// cells the calls bind to one of its elements must share one price. The plan gives them the
// coarsest of theirs; one the plan did not choose (a dictated price) is refused. Before, the
// helper read every binding at exponent 0 (poly's Horner loop over a table whose elements
// have their own prices; lin with two tables; acc with two locals), with exit 0: verify found
// every trial above its bound.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale emit %t/k.cpp -o %t/out -- > %t/emit.log 2>&1
// RUN: FileCheck %s --check-prefix=TABLE < %t/out/k_fx.c
// The table's elements keep their own prices (one binding): the helper's exponent table is theirs.
// TABLE: static const int8_t fxe_poly_c[3] = {-30, -33, -37}; /* price exponents of poly::c */
// RUN: %exitcode %fxscale verify %t/k.cpp --trials 500 -- 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY-DAG: | `horner` | 500 | 500 | 0 |
// VERIFY-DAG: | `pieces` | 500 | 500 | 0 |
// VERIFY-DAG: | `rows` | 500 | 500 | 0 |
// VERIFY-DAG: | `twice` | 500 | 500 | 0 |
// VERIFY: verify: clean
// acc's y is bound to a (near 100) and b (within 0.5): b takes a's coarser price, and says how
// many bits it has left over (headroom 7).
// RUN: %fxscale analyze %t/k.cpp --format table -- 2>/dev/null | FileCheck %s --check-prefix=PRICES
// PRICES: | `twice::a` | [99.5, 100.5] | proven | 2^-24 | Q7.24 | 0 |
// PRICES: | `twice::b` | [-0.499{{0*[0-9]*}}, 0.501] | proven | 2^-24 | Q7.24 | 7 |
// RUN: %exitcode %fxscale emit %t/dictated.cpp -o %t/out2 -- 2>&1 | FileCheck %s --check-prefix=DICT
// DICT: dictated.cpp:3:25: error: emit: the reference parameter 'y' of 'acc' is read by one emitted function for every call, which needs one price per element, but it is bound to St::a at 0.01, St::b at 2^-29 [fx-unsupported]
// DICT: exit: 2
// RUN: not test -e %t/out2/dictated_fx.c
// A locked price the binding moves is named like any price that must move:
// RUN: %fxscale analyze %t/one.cpp --format=json -o %t/lock.json -- 2>/dev/null
// RUN: cp %t/two.cpp %t/one.cpp && %exitcode %fxscale analyze %t/one.cpp --lock %t/lock.json -- 2>&1 | FileCheck %s --check-prefix=LOCK
// LOCK: one.cpp:3:66: error: the price of 'r::b' must move from its locked 2^-31 to 2^-24: a helper's reference parameter is bound to it and to r::a, and the one emitted helper reads them at one price [fx-lock-moved]
// LOCK: exit: 1

//--- k.cpp
#include "fx/annotate.h"
static const double kC[3] = {1.0, 0.125, 0.01};
static const double kA[2] = {1.0, 0.125};
static const double kB[2] = {0.75, 0.5};
static const double kR[2][2] = {{1.0, 0.125}, {0.75, 0.5}};
static double poly(const double (&c)[3], double t) {
  double s = 0.0;
  for (int i = 2; i >= 0; --i)
    s = s * t + c[i];
  return s;
}
static double lin(const double (&c)[2], double t) { return c[0] + c[1] * t; }
static void acc(double &y, double x) { y += x * 0.5; }
FX_KERNEL double horner(double x FX_RANGE(-1, 1)) { return poly(kC, x); }
FX_KERNEL double pieces(double x FX_RANGE(-1, 1)) { return x < 0.0 ? lin(kA, x) : lin(kB, x); }
FX_KERNEL double rows(double x FX_RANGE(-1, 1)) { return x < 0.0 ? lin(kR[0], x) : lin(kR[1], x); }
FX_KERNEL double twice(double x FX_RANGE(-1, 1)) {
  double a = 100.0, b = 0.001;
  acc(a, x);
  acc(b, x);
  return a + b;
}
//--- dictated.cpp
#include "fx/annotate.h"
struct St { double a FX_RANGE(-200, 200) FX_PRICE(0.01); double b FX_RANGE(-2, 2); };
static void acc(double &y, double x) { y = y * 0.5 + x; }
FX_KERNEL void both(St &s, double x FX_RANGE(-1, 1)) { acc(s.a, x); acc(s.b, x); }
//--- one.cpp
#include "fx/annotate.h"
static void acc(double &y, double x) { y += x * 0.5; }
FX_KERNEL double r(double x FX_RANGE(-1, 1)) { double a = 100.0, b = 0.001; a += x; acc(b, x); return a + b; }
//--- two.cpp
#include "fx/annotate.h"
static void acc(double &y, double x) { y += x * 0.5; }
FX_KERNEL double r(double x FX_RANGE(-1, 1)) { double a = 100.0, b = 0.001; acc(a, x); acc(b, x); return a + b; }
