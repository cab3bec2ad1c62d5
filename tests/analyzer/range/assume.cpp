// fx::range(e, lo, hi): proven when the analysis can show it (quiet, origin proven);
// otherwise an fx-unproven-range warning and everything computed from it is assumed.
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s --check-prefix=JSON
#include "fx/annotate.h"

FX_KERNEL double k(double a FX_RANGE(-1.0, 1.0), double b FX_RANGE(-1.0, 1.0)) {
  double provable = fx::range(a * 0.5, -0.5, 0.5); // quiet: [-0.5, 0.5] exactly
  double physical = fx::range(a - b, -0.1, 0.1);
  // CHECK: assume.cpp:[[@LINE-1]]:21: warning: fx::range assumption not proven: the value's range is [-2, 2]; the analysis assumes it (checked at run time by the verification build) [fx-unproven-range]
  return provable + physical;
}
// JSON-LABEL: "name": "k::physical",
// JSON: "origin": "assumed",
// JSON-LABEL: "name": "k::provable",
// JSON: "origin": "proven",
