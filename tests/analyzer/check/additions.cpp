// Mixed-scale additions: an addend shifted right by at least --min-lost-bits (default 4)
// is fx-precision-loss; an addend entirely below the result's LSB is fx-operand-lost.
// Beside them, the quiet cases with their reasons.
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
// RUN: %fxscale analyze --min-lost-bits=20 %s -- 2>&1 | FileCheck %s --check-prefix=LAX -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

FX_KERNEL double k(double big FX_RANGE(-1000.0, 1000.0), double small FX_RANGE(-1e-3, 1e-3),
                   double tiny FX_RANGE(-1e-8, 1e-8), double half FX_RANGE(-0.5, 0.5)) {
  double a = big + small; // small: 2^-40 -> 2^-21, 19 bits lost
  // CHECK: additions.cpp:[[@LINE-1]]:20: warning: the right operand of '+' loses 19 bits to alignment (price 2^-40 -> 2^-21), adding up to 2.38e-07 of error [fx-precision-loss]
  // CHECK: note: 'small' has range [-0.001, 0.001] at price 2^-40
  // CHECK: note: the result's range [-1000, 1000] needs the coarser price 2^-21
  // CHECK: note: suggested fix:
  double b = big - tiny; // tiny is below 2^-21 entirely
  // CHECK: additions.cpp:[[@LINE-1]]:20: warning: the right operand of '-' is lost: its range [-1e-08, 1e-08] is entirely below the result's LSB 2^-21 (4.77e-07), so it always aligns to 0 [fx-operand-lost]
  // CHECK: note: the result's range
  // CHECK: note: suggested fix:
  // LAX: additions.cpp:[[@LINE-4]]:20: warning: the right operand of '-' is lost
  double c = half + half; // quiet: one bit of growth, below the threshold
  double d = small + 0.0; // quiet: an exact zero addend
  double e = big + 0.5;   // quiet: 0.5 is exact at 2^-21
  // The sum of everything: c (at 2^-30) and d (at 2^-40) are aligned to the total's 2^-20;
  // a, b and e lose one bit, below the threshold.
  return a + b + c + d + e;
  // CHECK: additions.cpp:[[@LINE-1]]:18: warning: the right operand of '+' loses 10 bits to alignment (price 2^-30 -> 2^-20)
  // CHECK: additions.cpp:[[@LINE-2]]:22: warning: the right operand of '+' loses 20 bits to alignment (price 2^-40 -> 2^-20)
  // LAX: additions.cpp:[[@LINE-3]]:22: warning: the right operand of '+' loses 20 bits
}
