// Loop-carried state starts from its annotation; a kernel that pushes it outside from a
// state and input inside their annotations refutes the annotation: fx-refuted-range at the
// store, naming them (the range stays marked assumed). Saturating the update proves it.
// Comparisons refine the branch they guard.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
// RUN: %exitcode %fxscale analyze --format=json %s -- | FileCheck %s --check-prefix=JSON
#include "fx/annotate.h"
#include <cmath>

struct S {
  double drift FX_RANGE(-1.0, 1.0);
  double sat FX_RANGE(-1.0, 1.0);
  int count FX_RANGE(0, 16);
};

FX_KERNEL void step(S &s, double u FX_RANGE(-0.01, 0.01)) {
  s.drift = s.drift + u;
  // CHECK: state.cpp:[[@LINE-1]]:11: error: 'S::drift' leaves its annotation [-1, 1]: it is -1.01 when step is called with S::drift = -1, S::sat = -1, S::count = {{[0-9]+}}, step::u = -0.01 [fx-refuted-range]
  // CHECK: note: annotation of 'S::drift' here
  // CHECK: note: replay: a CSV for fxscale verify --inputs: 'kernel,S::drift,S::sat,S::count,step::u' / 'step,-1,-1,{{[0-9]+}},-0.01'
  // CHECK: note: suggested fix: widen the annotation
  // CHECK: state.cpp:[[@LINE-5]]:23: warning: the right operand of '+' loses 7 bits to alignment (price 2^-37 -> 2^-30), adding up to 4.66e-10 of error [fx-precision-loss]
  // Saturated at the annotation: proven (the same 7-bit alignment loss as above).
  s.sat = std::fmin(std::fmax(s.sat + u, -1.0), 1.0);
  // CHECK: state.cpp:[[@LINE-1]]:39: warning: the right operand of '+' loses 7 bits
  // Quiet: the guard keeps count + 1 <= 16.
  if (s.count < 16)
    s.count = s.count + 1;
}
// JSON-LABEL: "name": "S::drift",
// JSON: "origin": "assumed",
// JSON-LABEL: "name": "S::sat",
// JSON: "origin": "proven",
