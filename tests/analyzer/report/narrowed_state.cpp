// State priced for the hull of what the kernels store, whose word cannot hold every value of
// its annotation, is named in the text report's closing note and given its annotated_range
// in JSON. Found by a newcomer's trial: Delay::y, annotated [-10, 10], was priced 2^-30 for
// the stores' [-1, 1]; a host that started the delay line at 8.0 (inside the annotation) got
// 2.0 back, and only a comment in the emitted fx_types.h said so. The hull is used only because a
// kernel initialises both (delay_reset): without it the host's value would reach them and they
// keep their annotations (range/uninitialised_state.cpp).
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s
// CHECK: fxscale: note: 1 state value is priced for the hull of what the kernels store, whose word cannot hold every value of the annotation: Delay::y annotated [-10, 10], priced for [-1, 1]. This assumes the kernels alone set them: a host that sets one must stay inside
// CHECK: exit: 0
// RUN: %fxscale analyze %s --format json -- | FileCheck %s --check-prefix=JSON
// JSON: "annotated_range": [
// JSON-NEXT: -10,
// JSON-NEXT: 10
// JSON: "name": "Delay::y"
// JSON-NOT: "annotated_range"
// Without refinement the annotation is priced, and there is nothing to say.
// RUN: %exitcode %fxscale analyze %s --no-refine-state -- 2>&1 | FileCheck %s --check-prefix=WHOLE --implicit-check-not='fxscale: note'
// WHOLE: exit: 0
#include "fx/annotate.h"
struct Delay {
  double y FX_RANGE(-10.0, 10.0);
};
// Gain's stores [-1, 1] fit its word at the annotation's price too: not named
struct Gain {
  double g FX_RANGE(-1.5, 1.5);
};
FX_KERNEL void delay_reset(Delay &s, Gain &k) {
  s.y = 0.0;
  k.g = 1.0;
}
FX_KERNEL double delay_step(Delay &s, Gain &k, double u FX_RANGE(-1.0, 1.0)) {
  const double r = s.y * k.g;
  s.y = u;
  k.g = u;
  return r;
}
