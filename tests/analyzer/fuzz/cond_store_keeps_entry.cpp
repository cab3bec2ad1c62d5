// Reduced from an outsider's hostile kernel (stop 18): a state field written on one branch
// only. Where the branch is not taken the field keeps its entry value, so with
// --no-refine-state (entry = its annotation [-16, 16]) its range is [-16, 16], not the
// store's [-0.5, 0.5]: it was priced Q0.31 and verify found 212 values above their bound.
// By default the entry is the stores' proven hull, and the price stays Q0.31. Either way
// the condition can flip (v[0] is rounded to its price on entry), and the error bound
// covers the jump between the stored and the kept value.
// RUN: %fxscale analyze --format=table --no-refine-state %s -- 2>&1 | FileCheck --check-prefix=ANN %s
// RUN: %fxscale analyze --format=table %s -- 2>&1 | FileCheck --check-prefix=HULL %s
// RUN: %exitcode %fxscale verify --no-refine-state %s --trials=300 -- 2>&1 | FileCheck %s
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

struct St { double a FX_RANGE(-16.0, 16.0); double b FX_RANGE(-16.0, 16.0); };
struct In { double v[2] FX_RANGE(-1.0, 1.0); };

FX_KERNEL void cond_store(St &s, const In &in) {
  if (in.v[0] > 0.5)
    s.b = in.v[1] * 0.5;
}
// ANN: | `St::b` | [-16, 16] | proven | 2^-26 | Q5.26 | 0 | 32.0{{[0-9]*}} |
// HULL: | `St::b` | [-0.5, 0.5] | proven | 2^-31 | Q0.31 | 0 | 1.0{{[0-9]*}} |
// CHECK: | `cond_store` | 300 | 300 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 |
// CHECK: verify: clean
// CHECK: exit: 0
