// fx-precision-loss at a store, both ways: a value rounded to the coarser price its
// destination's other, larger values set (one variable for two sizes); and a value formed at
// the coarser price its expression's other values set (one product in a loop over elements of
// different sizes) stored into a variable that would keep its bits. The bits are counted from
// the finest price the destination's word would give the stored values themselves, so a
// quotient formed in 64 bits, at a price no word holds, and stored into the variable its own
// range prices, is quiet: nothing is lost to another size. A store the analysis narrows (an
// annotation Z3 proves) prices the expression for what it stores.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double mixed(double small FX_RANGE(-0.001, 0.001), double big FX_RANGE(-1000, 1000)) {
  double v = small * 0.5;
  // CHECK: stores.cpp:[[@LINE-1]]:10: warning: the value stored into 'mixed::v' loses 20 bits (price 2^-41 -> 2^-21): its range [-0.0005, 0.0005] is stored at the price set by 'mixed::v''s whole range [-1000, 1000] [fx-precision-loss]
  // CHECK: note: 'mixed::v' holds values of very different sizes
  // CHECK: note: suggested fix: use a separate variable for each magnitude
  const double a = v;
  v = big;
  return a + v;
  // CHECK: stores.cpp:[[@LINE-1]]:10: warning: the left operand of '+' loses 20 bits to alignment
}

// One product for two scales (the VS block 4.2 normalisation sw[j] = sig0[j] / sigma): the
// product's price is set by the larger element's, and the smaller loses bits before its own
// variable, whose price would keep them.
struct Scaled {
  double a, b;
};
FX_KERNEL void scales(double big FX_RANGE(1e-3, 5.8e-3), double small FX_RANGE(1e-9, 1.6e-8),
                      double inv FX_RANGE(1e4, 1e6), Scaled &out) {
  double s[2];
  s[0] = big;
  s[1] = small;
  double w[2];
  for (int j = 0; j < 2; ++j)
    w[j] = s[j] * inv;
  // CHECK: stores.cpp:[[@LINE-1]]:10: warning: the value stored into 'scales::w[1]' loses 18 bits: it is formed at price 2^-18, which the expression's whole range [1e-05, 5800] sets (one price for every iteration or call), while its own values [1e-05, 0.016] would keep them ('scales::w[1]' is at 2^-36) [fx-precision-loss]
  // CHECK: note: one expression computes values of very different sizes here
  // CHECK: note: suggested fix: compute each magnitude in its own expression
  out.a = w[0];
  out.b = w[1];
}
// The same as one statement per element: quiet.
FX_KERNEL void scales_apart(double big FX_RANGE(1e-3, 5.8e-3), double small FX_RANGE(1e-9, 1.6e-8),
                            double inv FX_RANGE(1e4, 1e6), Scaled &out) {
  double w[2];
  w[0] = big * inv;
  w[1] = small * inv;
  out.a = w[0];
  out.b = w[1];
}

// The Potter gain of the VS split estimator: pp in a double word (28 bits of dynamic range),
// sphi / (pp + 1) formed in 64 bits at a price far finer than a word holds, and stored into
// kg at 2^-31, the price kg's own range [-0.5, 0.5] has in a word.
FX_KERNEL double gain(double sphi FX_RANGE(-2.4e4, 2.4e4), double phi FX_RANGE(-8.4e3, 8.4e3)) {
  double pp FX_WIDE = phi * phi;
  fx::assume(sphi * sphi <= pp);
  // CHECK: stores.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven
  const double kg = fx::range(sphi / (pp + 1.0), -0.5, 0.5);
  return kg;
}
// A double word's sum stored into a one-word local: the accumulation FX_WIDE asked for is
// rounded to one word every call (31 bits here), and stored back into the double word. It
// was quiet (the local's own range prices it: nothing lost "to another size"). With FX_WIDE on
// d as well, the same kernel is quiet but for the addend's alignment.
struct Nav {
  double dist FX_RANGE(0, 1e6) FX_WIDE;
};
FX_KERNEL void travel(Nav &n, double v FX_RANGE(0, 300), double dt FX_RANGE(0.001, 0.01)) {
  double d = n.dist + v * dt;
  // CHECK: stores.cpp:[[@LINE-1]]:10: warning: the value stored into 'travel::d' loses 31 bits: a double word at price 2^-42 is narrowed to 'travel::d''s one word at 2^-11 [fx-precision-loss]
  // CHECK: note: 'travel::d' is one word
  // CHECK: note: suggested fix: put FX_WIDE on 'travel::d' to keep the double word
  // CHECK: stores.cpp:[[@LINE-4]]:25: warning: the right operand of '+' loses 18 bits to alignment
  n.dist = fmin(d, 1e6);
}
FX_KERNEL void travel_wide(Nav &n, double v FX_RANGE(0, 300), double dt FX_RANGE(0.001, 0.01)) {
  double d FX_WIDE = n.dist + v * dt;
  // CHECK: stores.cpp:[[@LINE-1]]:33: warning: the right operand of '+' loses 18 bits to alignment
  n.dist = fmin(d, 1e6);
}
// The same double word handed on in one word that feeds no double word again (an output, as
// the VS estimates are): quiet, the narrowing is the interface.
FX_KERNEL double travelled(const Nav &n, double v FX_RANGE(0, 300)) {
  double shown = n.dist + v;
  return shown * 0.001;
}
// CHECK: exit: 0
