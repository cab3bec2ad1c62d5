// Every input needs a range: a kernel parameter or a read-only struct field without one is
// an fx-annotation error naming it (exit 2); state read before it is written likewise.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

struct In {
  double ranged FX_RANGE(0.0, 1.0);
  double bare;
  // CHECK-DAG: missing_range.cpp:[[@LINE-1]]:10: error: input 'In::bare' has no range: annotate it with FX_RANGE(lo, hi) [fx-annotation]
};
struct State {
  double acc;
  // CHECK-DAG: missing_range.cpp:[[@LINE-1]]:10: error: 'State::acc' is read but has no range and is not written first
};

FX_KERNEL double k(State &s, const In &in, double gain) {
  // CHECK-DAG: missing_range.cpp:[[@LINE-1]]:51: error: input 'k::gain' has no range: annotate it with FX_RANGE(lo, hi) [fx-annotation]
  s.acc = s.acc + in.ranged * gain + in.bare;
  return s.acc;
}
// Quiet: a local written before it is read needs no annotation.
FX_KERNEL double quiet(const In &in) {
  double t;
  t = in.ranged * 2.0;
  return t;
}
// CHECK: exit: 2
