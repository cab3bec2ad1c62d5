// Reduced from an outsider's hostile kernel (stop 18): a state cell written only after a
// loop that may return early. On the early return `b` keeps its entry value, whose range is
// the hull of every store of the first pass ([-2.04, 2.04]); the cell's range was built
// from its loads and stores only ([-1.94, 1.94]), so its price was Q1.30 and an entry
// value above 2 wrapped (verify: 4 values above their bound by up to 2.7e6 times, exit 0 for
// analyze and emit). The values a kernel's state holds on return are part of its range now.
// RUN: %fxscale analyze --format=table %s -- 2>&1 | FileCheck --check-prefix=RANGE %s
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
// RUN: %exitcode %fxscale verify --no-refine-state %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

struct St { double a FX_RANGE(-16.0, 16.0); double b FX_RANGE(-16.0, 16.0); };
struct In { double v[6] FX_RANGE(-1.0, 1.0); };

FX_KERNEL void early(St &s, const In &in) {
  for (int i = 0; i < 6; ++i) {
    s.a = fx::range(s.a * 0.5 + in.v[i], -16.0, 16.0);
    if (in.v[i] > 0.5)
      return;
  }
  s.b = s.a * 0.92;
}
// RANGE: | `St::b` | [-2.04125{{[0-9]*}}, 2.04125{{[0-9]*}}] | proven | 2^-29 | Q2.29 |
// CHECK: | `early` | 300 | 600 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 |
// CHECK: verify: clean
// CHECK: exit: 0
