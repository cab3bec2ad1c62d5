// Malformed annotations are fx-annotation errors at the annotation; an input without a
// range is an error naming it. Exit 2.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

struct Bad {
  double reversed FX_RANGE(1.0, -1.0);
  // CHECK: annotations.cpp:[[@LINE-1]]:19: error: range lower bound 1 exceeds upper bound -1 [fx-annotation]
  double nan_bound FX_RANGE(0.0, __builtin_nan(""));
  // CHECK: annotations.cpp:[[@LINE-1]]:20: error: annotation bound is NaN [fx-annotation]
  double inf_bound FX_RANGE(-__builtin_inf(), 1.0);
  // CHECK: annotations.cpp:[[@LINE-1]]:20: error: annotation bound is infinite [fx-annotation]
  double zero_price FX_PRICE(0.0) FX_RANGE(0.0, 1.0);
  // CHECK: annotations.cpp:[[@LINE-1]]:21: error: price must be positive [fx-annotation]
  double fine FX_RANGE(-2.0, 2.0) FX_PRICE(0.5);
};

FX_KERNEL double k(const Bad &b) {
  return b.reversed + b.nan_bound + b.inf_bound + b.zero_price + b.fine;
}
// CHECK: exit: 2
