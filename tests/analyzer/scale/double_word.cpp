// Double words (FX_WIDE, runtime/fx_runtime.h): a value held in an int64_t of 62 bits and a
// sign, priced as a 63-bit word. The accumulator of four squares over [0, 2.56e8] gets 2^-34
// (2.56e8 / 2^-34 = 4.4e18 <= 2^62) where one word gives 2^-3, and its bound drops from
// 0.43 (four roundings at 2^-3) to the inputs' quantisation carried through the squares.
// The products feeding it are formed in the double word (fx_mul_wide: exact). emit writes
// int64_t and the double-word runtime; verify runs it against the float original under both
// targets, with double-word state, parameters and results (state.cpp). An operation that takes
// one word (sqrt) reads a double word narrowed once to the finest price of one word holding it
// (narrowed.cpp: 2^-11 for [1, 1e6 + 1]), a rounding the bound includes; fmin and fmax (a
// saturation) compare the double word as it is and keep the result in one (fx_wmin_at), as
// does the sum it feeds. Bad uses of FX_WIDE are fx-annotation.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze --format=json %t/acc.cpp -- | FileCheck %s --check-prefix=WIDE
// WIDE:      "error": 0.122070312
// WIDE:      "name": "gain::pp",
// WIDE:      "price": 5.8207660913467407e-11,
// WIDE-NEXT: "q_format": "Q29.34",
// WIDE:      "word_bits": 64
// RUN: sed 's/ FX_WIDE//' %t/acc.cpp > %t/narrow.cpp
// RUN: %fxscale analyze --format=json %t/narrow.cpp -- | FileCheck %s --check-prefix=NARROW
// NARROW:      "error": 0.43457031
// NARROW:      "name": "gain::pp",
// NARROW:      "price": 0.125,
// NARROW-NEXT: "q_format": "Q28.3",
// NARROW:      "word_bits": 32
// RUN: %fxscale emit %t/acc.cpp -o %t/out -- && FileCheck %s --check-prefix=EMIT < %t/out/acc_fx.c
// EMIT: int32_t gain(const struct In *in) {
// EMIT: int64_t pp;
// EMIT: pp = fx_wadd(pp, fx_wscale(fx_mul_wide(in->phi[j], in->phi[j], 0), 2));
// EMIT: return fx_wnarrow(fx_wdiv(INT32_C(1073741824) /* 1 */, fx_wadd(pp, fx_wscale(INT32_C(1073741824) /* 1 */, -4)), 65), 31);
// RUN: %fxscale emit %t/state.cpp -o %t/out2 -- && FileCheck %s --check-prefix=STATE < %t/out2/fx_types.h
// STATE: int64_t sum; /* [0, 1e+06], price 2^-42 */
// STATE: #define FX_PRICE_Acc_sum 2.2737367544323206e-13 /* Acc::sum: 2^-42, Q21.42 in a double word (int64_t); range [0, 1e+06] */
// STATE: static inline int64_t Acc_sum_to_raw(double v) {
// RUN: %fxscale verify --trials 300 %t/acc.cpp %t/state.cpp -- | FileCheck %s --check-prefix=VERIFY
// RUN: %fxscale verify --trials 300 --target truncating %t/acc.cpp %t/state.cpp -- | FileCheck %s --check-prefix=VERIFY
// VERIFY-DAG: | `mean_square` | 300 | {{[0-9]+}} | 0 |
// VERIFY-DAG: | `wide_dot` | 300 | 300 | 0 |
// VERIFY-DAG: | `gain` | 300 | 300 | 0 |
// VERIFY: verify: clean
// RUN: %fxscale emit %t/narrowed.cpp -o %t/out3 -- && FileCheck %s --check-prefix=NARROWED < %t/out3/narrowed_fx.c
// NARROWED: return fx_wnarrow(fx_wadd(fx_wscale(fx_sqrt(fx_wnarrow(s, 31), -11, -21), -31), fx_wscale(fx_wmin_at(s, -42, INT32_C(1073741824) /* 2 */, -29, -60), 8)), 31);
// RUN: %fxscale verify --trials 300 %t/narrowed.cpp -- | FileCheck %s --check-prefix=VERIFY2
// VERIFY2: | `k` | 300 | 300 | 0 |
// VERIFY2: verify: clean
// A double word at 2^-55 holding up to 100 rad: 62 bits, more than a double's 53, so verify
// judges the fixed value against the exact reference in long double (in double, a correct
// integrator was reported 62 times its bound: 64 LSB of double rounding).
// RUN: %fxscale verify --trials 300 %t/integ.cpp -- | FileCheck %s --check-prefix=INTEG
// RUN: %fxscale verify --trials 300 --target truncating %t/integ.cpp -- | FileCheck %s --check-prefix=INTEG
// INTEG: | `integrate` | 300 | {{[0-9]+}} | 0 |
// INTEG: verify: clean
// A double word stored into a field of a dictated price (an interface word, not a power of two):
// multiplied by the price ratio in the exact product and rounded once to the field's price
// (it was narrowed to one word at its own price first, 31 bits too fine: saturated; fxfuzz
// --wide seed 3000011 found it once fmin/fmax kept the double word).
// RUN: %fxscale emit %t/dictated.cpp -o %t/out4 -- && FileCheck %s --check-prefix=DICTATED < %t/out4/dictated_fx.c
// DICTATED: o->y = fx_wnarrow(fx_wmul(fx_wmin_at(fx_wmax_at(
// RUN: %fxscale verify --trials 300 %t/dictated.cpp -- | FileCheck %s --check-prefix=VERIFY3
// RUN: %fxscale verify --trials 300 --target truncating %t/dictated.cpp -- | FileCheck %s --check-prefix=VERIFY3
// VERIFY3: | `k` | 300 | 300 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 |
// VERIFY3: verify: clean
// A clamp of one-word values stored straight into a double word is formed there (its operands
// widened), so nothing is lost at the store (it was formed in one word and reported as losing
// 31 bits that it did not have: an outsider's trial).
// RUN: %exitcode %fxscale analyze %t/widemin.cpp -- 2>&1 | FileCheck %s --check-prefix=WIDEMIN -implicit-check-not='{{warning|error}}:'
// WIDEMIN: exit: 0
// RUN: %fxscale emit %t/widemin.cpp -o %t/out5 -- && FileCheck %s --check-prefix=WIDEMIN-C < %t/out5/widemin_fx.c
// WIDEMIN-C: a = fx_wmin_at(
// RUN: %exitcode %fxscale analyze %t/bad.cpp -- 2>&1 | FileCheck %s --check-prefix=BAD
// BAD: bad.cpp:3:9: error: FX_WIDE on 'Io::n', an integer: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:4:13: error: FX_WIDE on 'Io::flag', a bool: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:5:16: error: FX_WIDE on 'Io::pulse', which has a dictated price: FX_PRICE fixes a 32-bit interface, and a double word takes the price fxscale chooses [fx-annotation]
// BAD: bad.cpp:5:16: note: suggested fix: keep one of FX_WIDE and FX_PRICE
// BAD: bad.cpp:10:9: error: FX_WIDE on 'k::i', an integer: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:14:11: error: FX_WIDE on 'nothing', a function returning nothing: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:16:28: error: FX_WIDE on 'k2::io', a struct: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:16:28: note: suggested fix: put FX_WIDE on the struct's real fields that need it
// BAD: exit: 2
// FX_WIDE on a loop counter (an integer) and on a named constant (folded into its uses, so
// never held in a double word) were dropped silently (an outsider's trial): errors now.
// RUN: %exitcode %fxscale analyze %t/badmore.cpp -- 2>&1 | FileCheck %s --check-prefix=BADMORE
// BADMORE-DAG: badmore.cpp:2:23: error: FX_WIDE on 'c', a constant: constants are folded into the expressions that use them; a double word holds a value computed at run time [fx-annotation]
// BADMORE-DAG: badmore.cpp:5:42: error: an annotation on the loop counter 'j' is not read: its range is the loop's [fx-annotation]
// BADMORE: exit: 2
// RUN: %exitcode %fxscale analyze %t/loopwide.cpp -- 2>&1 | FileCheck %s --check-prefix=LOOPWIDE
// LOOPWIDE: loopwide.cpp:4:14: error: FX_WIDE on 'k::i', an integer: only a real value can be held in a double word [fx-annotation]
// LOOPWIDE: exit: 2
// RUN: %exitcode %fxscale analyze %t/widetable.cpp -- 2>&1 | FileCheck %s --check-prefix=WIDETABLE
// WIDETABLE: widetable.cpp:2:29: error: FX_WIDE on 'taps', a constant: constants are emitted in one word; a double word holds a value computed at run time [fx-annotation]
// WIDETABLE: exit: 2
// RUN: %exitcode %fxscale analyze %t/args.cpp -- 2>&1 | FileCheck %s --check-prefix=ARGS
// ARGS: args.cpp:2:59: error: fx.wide takes no arguments [fx-annotation]
// ARGS: exit: 2
// RUN: %exitcode %fxscale analyze %t/typedef.cpp -- 2>&1 | FileCheck %s --check-prefix=TYPEDEF
// TYPEDEF: typedef.cpp:2:21: error: an annotation on a typedef or using declaration is not read (fxscale reads annotations on variables, parameters, fields and functions) [fx-annotation]
// TYPEDEF: exit: 2
//--- acc.cpp
#include "fx/annotate.h"
struct In {
  double phi[4] FX_RANGE(-8000, 8000);
};
FX_KERNEL double gain(const In &in) {
  double pp FX_WIDE = 0.0;
  for (int j = 0; j < 4; ++j)
    pp += in.phi[j] * in.phi[j];
  return 1.0 / (pp + 1.0);
}
//--- state.cpp
#include "fx/annotate.h"
// A running sum of squared residuals and its mean square: the sum in a double word.
struct Acc {
  double sum FX_WIDE FX_RANGE(0.0, 1.0e6);
  double n FX_RANGE(0.0, 1.0e6);
};
FX_KERNEL double mean_square(Acc &a, double r FX_RANGE(-1.0, 1.0)) {
  a.sum = fx::range(a.sum + r * r, 0.0, 1.0e6);
  a.n = fx::range(a.n + 1.0, 0.0, 1.0e6);
  return a.sum / (a.n + 1.0);
}
FX_KERNEL FX_WIDE double wide_dot(double x FX_WIDE FX_RANGE(-1000.0, 1000.0), double y FX_RANGE(-1.0, 1.0)) {
  return x * y + 1e-9 * x;
}
//--- narrowed.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL double k(double x FX_RANGE(0.0, 1000.0)) {
  double s FX_WIDE = x * x + 1.0;
  return sqrt(s) + fmin(s, 2.0);
}
//--- dictated.cpp
#include "fx/annotate.h"
#include <cmath>
struct Out {
  double y FX_RANGE(-100.0, 100.0) FX_PRICE(2.5e-7);
};
FX_KERNEL void k(double x FX_RANGE(0.0, 1000.0), Out &o) {
  double s FX_WIDE = x * x - 20.0;
  o.y = fmin(fmax(s, -100.0), 100.0);
}
//--- widemin.cpp
#include "fx/annotate.h"
#include <cmath>
FX_KERNEL FX_WIDE double f(double x FX_RANGE(-1.0, 1.0)) {
  double a FX_WIDE = fmin(x, 0.5);
  return a;
}
//--- integ.cpp
#include "fx/annotate.h"
// A drift angle integrated over a long mission: 1 ms steps of a rate up to 1e-6 rad/s.
struct Att {
  double theta FX_WIDE FX_RANGE(-100.0, 100.0);
};
FX_KERNEL void integrate(Att &a, double rate FX_RANGE(-1e-6, 1e-6)) {
  a.theta = fx::range(a.theta + rate * 0.001, -100.0, 100.0);
}
//--- bad.cpp
#include "fx/annotate.h"
struct Io {
  int n FX_WIDE FX_RANGE(0, 10);
  bool flag FX_WIDE;
  double pulse FX_WIDE FX_PRICE(1e-6) FX_RANGE(-1.0, 1.0);
  double x FX_RANGE(-1.0, 1.0);
};
FX_KERNEL double k(Io &io);
FX_KERNEL double k(Io &io) {
  int i FX_WIDE = io.n;
  io.x = io.x * 0.5 * i;
  return io.x + io.pulse + (io.flag ? 1.0 : 0.0);
}
FX_KERNEL FX_WIDE void nothing(Io &io);
FX_KERNEL void nothing(Io &io) { io.x = 0.0; }
FX_KERNEL double k2(Io &io FX_WIDE) { return io.x; }
//--- badmore.cpp
#include "fx/annotate.h"
static const double c FX_WIDE = 0.1;
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) for (int j FX_RANGE(0, 3) = 0; j < 4; ++j)
    s += c * x;
  return s;
}
//--- loopwide.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) {
  double s = 0.0;
  for (int i FX_WIDE = 0; i < 4; ++i)
    s += x;
  return s;
}
//--- widetable.cpp
#include "fx/annotate.h"
static const double taps[3] FX_WIDE = {0.25, 0.5, 0.25};
FX_KERNEL double k(const double (&x)[3] FX_RANGE(-1.0, 1.0)) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    s += taps[i] * x[i];
  return s;
}
//--- args.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(0, 1) __attribute__((annotate("fx.wide", 3)))) { return x; }
//--- typedef.cpp
#include "fx/annotate.h"
typedef double real FX_WIDE;
FX_KERNEL real f(real x FX_RANGE(-1, 1)) { return x * x; }
