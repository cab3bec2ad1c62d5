// A value whose range excludes zero but whose smallest magnitude keeps fewer than
// --min-significant-bits (default 8) bits at its price is fx-dynamic-range, both at the
// declaration and at a store into a value whose price another range set. This is the raw
// covariance problem: a variance of 1e-20 stored at the price set by one of 3.4e-5.
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"
#include <cmath>

struct Cov {
  double var FX_RANGE(0.0, 3.4e-5);
  // CHECK: dynamic_range.cpp:[[@LINE-1]]:10: warning: 'Cov::var' spans [1e-20, 3.364e-05] (51.6 bits of magnitude): at price 2^-45 its smallest values keep 0 significant bits [fx-dynamic-range]
};

FX_KERNEL void prior_big(Cov &c, double sig FX_RANGE(1e-3, 5.8e-3)) {
  c.var = sig * sig; // quiet: [1e-6, 3.4e-5] keeps 25 bits at 2^-45
}
FX_KERNEL void prior_small(Cov &c, double sig FX_RANGE(1e-10, 1.6e-8)) {
  c.var = sig * sig; // [1e-20, 2.6e-16]: below 2^-45 entirely
  // CHECK: dynamic_range.cpp:[[@LINE-1]]:9: warning: value stored into 'Cov::var' ranges over [1e-20, 2.56e-16], but the price of 'Cov::var' (2^-45, set by its range [1e-20, 3.364e-05]) keeps only 0 significant bits of its smallest values (they round to zero) [fx-dynamic-range]
  // CHECK: note: 'Cov::var' is declared here; one price holds all its values
  // CHECK: note: suggested fix:
}
