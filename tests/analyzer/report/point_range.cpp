// An input that can only be one point of its price's grid (FX_RANGE(0, 0)) is held exactly:
// bound 0, and a sum of it with a constant is exact too. They were 2.3e-10 (half an LSB of
// input quantisation) and 5e-324 (an outward rounding of the cap 0). An overflow names the
// operation as a reader does ("the product", "the constant 1e+300"), not the IR's op names
// ('mul', 'const'). From a newcomer's trial.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze %t/point.cpp --format table -- | FileCheck %s
// CHECK: | `z::return` | [1, 1] | proven | 2^-30 | Q1.30 | 0 | 0 | exact |
// CHECK: | `z::x` | [0, 0] | proven | {{.*}} | 0 | exact |
// RUN: %exitcode %fxscale analyze %t/huge.cpp -- 2>&1 | FileCheck %s --check-prefix=HUGE
// HUGE: huge.cpp:2:63: error: the product has a range beyond the magnitudes fxscale prices: no price is safe [fx-overflow]
// HUGE: huge.cpp:2:65: error: the constant 1e+300 has a range beyond the magnitudes fxscale prices: no price is safe [fx-overflow]
// HUGE: exit: 1
//--- point.cpp
#include "fx/annotate.h"
FX_KERNEL double z(double x FX_RANGE(0.0, 0.0), double y FX_RANGE(-1.0, 1.0)) { return x + 1.0 + y * 0.0; }
//--- huge.cpp
#include "fx/annotate.h"
FX_KERNEL double big(double x FX_RANGE(-1.0, 1.0)) { return x * 1e300 * 1e300; }
