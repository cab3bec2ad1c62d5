// The word holds the fixed-point value, not just the exact one: g = 1 / (1 + sqrt a) is
// below 1 for every a > 0, but a near 0 rounds to 0 at its price, and then g is exactly 1,
// which Q0.31 cannot hold; g gets Q1.30. With a kept away from 0 (the quiet case), the
// fixed value stays below 1 too and g keeps the finer price.
// RUN: %fxscale analyze --format=table %s -- | FileCheck %s
// RUN: %fxscale analyze --format=json %s -- | FileCheck --check-prefix=JSON %s
#include "fx/annotate.h"

#include <cmath>

struct Io {
  double tiny FX_RANGE(1e-12, 1.0); // rounds to 0 at 2^-30
  double away FX_RANGE(0.01, 1.0);
};

FX_KERNEL double near_zero(const Io &io) {
  const double g = 1.0 / (1.0 + sqrt(io.tiny));
  return g;
}

FX_KERNEL double kept_away(const Io &io) {
  const double h = 1.0 / (1.0 + sqrt(io.away));
  return h;
}
// CHECK: | `kept_away::h` | [0.5, 0.90909{{[0-9]*}}] | proven | 2^-31 | Q0.31 |
// CHECK: | `near_zero::g` | [0.5, 0.99999{{[0-9]*}}] | proven | 2^-30 | Q1.30 |
// The fixed-point values of g reach 1 exactly; those of h stay below 1 (JSON fixed_range).
// JSON: "exp": -31,
// JSON-NEXT: "file": "{{.*}}fixed_values.cpp",
// JSON-NEXT: "fixed_range": [
// JSON-NEXT: 0.49999
// JSON-NEXT: 0.90909
// JSON: "name": "kept_away::h",
// JSON: "exp": -30,
// JSON-NEXT: "file": "{{.*}}fixed_values.cpp",
// JSON-NEXT: "fixed_range": [
// JSON-NEXT: 0.49999
// JSON-NEXT: 1
// JSON-NEXT: ],
// JSON-NEXT: "headroom_bits": 0,
// JSON-NEXT: "line": 17,
// JSON-NEXT: "name": "near_zero::g",
