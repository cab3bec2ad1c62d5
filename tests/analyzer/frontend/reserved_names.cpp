// Names the emitted C99 cannot carry are refused at their declaration (frontend/Names.cpp).
// Found by a newcomer's trial: a local named fxt_1, like the temporary emit made for the
// common subexpression s.a * 0.25 inside the if, was hidden by it there, and the emitted C
// compiled cleanly and returned 0 for 0.4 (exit 0 from emit); a parameter named restrict
// and a kernel named round did not compile.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/captured.cpp -- 2>&1 | FileCheck %s --check-prefix=CAPTURED
// CAPTURED: captured.cpp:4:10: error: the local 'fxt_1' cannot be named so in the emitted C: names beginning fxt_ are the emitted code's own {{.*}} [fx-unsupported]
// CAPTURED: exit: 2
// RUN: %exitcode %fxscale emit -o %t/gen %t/captured.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: error: the local 'fxt_1'
// EMIT: exit: 2
// RUN: test ! -e %t/gen
// RUN: %exitcode %fxscale analyze %t/others.cpp -- 2>&1 | FileCheck %s --check-prefix=OTHERS
// OTHERS-DAG: others.cpp:3:8: error: the struct 'fx_state' cannot be named so in the emitted C: names beginning fx_ {{.*}} [fx-unsupported]
// OTHERS-DAG: others.cpp:4:10: error: the field 'FX_GAIN' cannot be named so in the emitted C: names beginning FX_ {{.*}} [fx-unsupported]
// OTHERS-DAG: others.cpp:6:31: error: the parameter 'restrict' cannot be named so in the emitted C: it is a keyword of C99, the language of the emitted code [fx-unsupported]
// OTHERS-DAG: others.cpp:6:18: error: the kernel 'round' cannot be named so in the emitted C: the C library has a function of that name {{.*}} [fx-unsupported]
// OTHERS-DAG: others.cpp:7:10: error: the local 'fxe_kT' cannot be named so {{.*}} [fx-unsupported]
// OTHERS-DAG: others.cpp:8:12: error: the local 'fxp_i' cannot be named so {{.*}} [fx-unsupported]
// OTHERS-DAG: others.cpp:13:15: error: the function 'y1' cannot be named so in the emitted C: the C library has a function of that name {{.*}} [fx-unsupported]
// OTHERS: exit: 2
// Names near them are the source's to use.
// RUN: %exitcode %fxscale analyze %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET --implicit-check-not='[fx-unsupported]'
// QUIET: exit: 0
//--- captured.cpp
#include "fx/annotate.h"
struct St { double a FX_RANGE(-1.0, 1.0); };
FX_KERNEL double c8(St &s, double x FX_RANGE(-1.0, 1.0)) {
  double fxt_1 = x * 0.5;
  double r = fxt_1;
  if (x > 0.0) {
    double y1 = s.a * 0.25 + fxt_1;
    double y2 = s.a * 0.25 - fxt_1;
    r = y1 + y2 + fxt_1;
  }
  return r;
}
//--- others.cpp
#include "fx/annotate.h"
static const double kT[2] = {0.5, 0.25};
struct fx_state {
  double FX_GAIN FX_RANGE(0, 1);
};
FX_KERNEL double round(double restrict FX_RANGE(-1, 1), fx_state &s) {
  double fxe_kT = kT[0] * restrict;
  for (int fxp_i = 0; fxp_i < 2; ++fxp_i)
    fxe_kT += kT[fxp_i] * s.FX_GAIN;
  return fxe_kT;
}
// a Bessel function of POSIX math.h (gcc's default gnu17 declares it)
static double y1(double v) { return v * 0.5; }
FX_KERNEL double bessel_named(double x FX_RANGE(-1, 1)) { return y1(x); }
//--- quiet.cpp
#include "fx/annotate.h"
struct fxstate {
  double fx FX_RANGE(0, 1);
};
FX_KERNEL double rounded(double fxt FX_RANGE(-1, 1), fxstate &s) {
  double my_fx_t = fxt * s.fx;
  return my_fx_t;
}
