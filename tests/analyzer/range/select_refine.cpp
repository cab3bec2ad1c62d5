// The arms of ?: are refined by its condition, as an if's arms are: a saturating counter
// and a clamp written as conditional expressions are proven inside their annotations (they
// were fx-unproven-range: [1, 11] and [-2, 2]). No kernel initialises the counter, so the
// host's value reaches it and it keeps its annotation, [0, 10] (before, it was narrowed to the
// hull of its stores, [1, 10], and a host's initial 0 was outside every range the analysis
// covered: range/uninitialised_state.cpp). An arm holding a call is not refined (its stores
// would have to be joined back).
// RUN: %exitcode %fxscale analyze --werror %s -- 2>&1 | FileCheck %s --check-prefix=PROVEN -implicit-check-not='{{warning|error}}:'
// PROVEN: exit: 0
// RUN: %fxscale analyze --format json %s -- | FileCheck %s --check-prefix=JSON
// JSON: "name": "Rl::hits",
// JSON-NEXT: "origin": "proven",
// JSON: "range": [
// JSON-NEXT: 0,
// JSON-NEXT: 10
#include "fx/annotate.h"

struct Rl {
  int hits FX_RANGE(0, 10);
  double level FX_RANGE(-1, 1);
};

FX_KERNEL void count(Rl &r, double x FX_RANGE(-2, 2)) {
  r.hits = r.hits < 10 ? r.hits + 1 : 10;
  r.level = x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}
