// A kernel's own reference parameter of an array type, whose elements have prices of their
// own, is read and written through an exponent table of those prices (the host binds it: its
// cells are the parameter's), and a helper it passes the array to uses the same table. Found
// by the seventh newcomer's trial: the table was built only from the cells calls bind, which a
// kernel has none of, so every exponent was 0 and every output was rounded to an integer
// (emit exit 0; verify: 1.07e9 times the bound; a biquad was off by 4 against bounds of 1e-8).
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale emit %t/k.cpp -o %t/k -- > /dev/null && FileCheck %s --check-prefix=K < %t/k/k_fx.c
// K: static const int8_t fxe_f_out[2] = {-30, -29}; /* price exponents of f::out */
// K: (*out)[i] = fx_rescale(s, -29, fxe_f_out[i]);
// RUN: %fxscale verify %t/k.cpp --trials 300 -- | FileCheck %s --check-prefix=VERIFY
// RUN: %fxscale emit %t/h.cpp -o %t/h -- > /dev/null && FileCheck %s --check-prefix=H < %t/h/h_fx.c
// H: static const int8_t fxe_fill_o[3] = {-30, -29, -29}; /* price exponents of fill::o */
// RUN: %fxscale verify %t/h.cpp --trials 300 -- | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean

//--- k.cpp
#include "fx/annotate.h"
FX_KERNEL void f(const double (&in)[2] FX_RANGE(-1, 1), double (&out)[2] FX_RANGE(-4, 4)) {
  double s = 0;
  for (int i = 0; i < 2; ++i) {
    s = s + in[i];
    out[i] = s;
  }
}
//--- h.cpp
#include "fx/annotate.h"
static void fill(double (&o)[3], double x) {
  for (int i = 0; i < 3; ++i)
    o[i] = x * (i + 1);
}
FX_KERNEL void g(double x FX_RANGE(-1, 1), double (&out)[3] FX_RANGE(-4, 4)) {
  fill(out, x);
}
