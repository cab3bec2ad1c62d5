// A divisor whose range contains zero, and sqrt of a range reaching below zero, are
// fx-domain errors (exit 1). Quiet beside them: a divisor bounded away from zero, and sqrt
// of a square (never negative).
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0), double r FX_RANGE(0.5, 2.0)) {
  double q = 1.0 / (r - 1.0);
  // CHECK-DAG: domain.cpp:[[@LINE-1]]:18: error: divisor range [-0.5, 1] contains zero [fx-domain]
  // CHECK-DAG: domain.cpp:[[@LINE-2]]:10: error: 'k::q' has no finite range: no price is safe [fx-overflow]
  double s = std::sqrt(x);
  // CHECK: domain.cpp:[[@LINE-1]]:14: error: sqrt of a range reaching below zero [-1, 1] [fx-domain]
  double ok = 1.0 / r + std::sqrt(x * x);
  return ok + s + 0.0 * q;
}
// CHECK: exit: 1
