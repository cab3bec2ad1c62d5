// --lock on a saturation whose branch the fixed-point code may decide otherwise: the arms
// are refined by the condition relaxed by the error bounds (range/Flips.cpp exec_flip), so
// `out` holds [-1, 1] in fixed point too and keeps its locked price when the input widens;
// only u and x must move. Found by the seventh newcomer's trial: the arms ran unrefined,
// out's fixed-point values reached [-32, 32], and fx-lock-moved said "its range [-1, 1] does
// not fit a 32-bit word at the locked price" of 2^-27, which holds 16. Where the fixed-point
// values, not the exact range, set the word, the message now names them (scale/Scale.cpp,
// held_note).
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp
// RUN: %fxscale analyze %t/k.cpp --format json -o %t/lock.json --
// RUN: sed -e 's/FX_RANGE(-2, 2)/FX_RANGE(-8, 8)/' %s > %t/k.cpp
// RUN: %exitcode %fxscale analyze %t/k.cpp --lock %t/lock.json -- 2>&1 | FileCheck %s --implicit-check-not="'sat::out' must move"
// CHECK-DAG: error: the price of 'sat::u' must move from its locked 2^-27 to 2^-25: its range [-32, 32] does not fit a 32-bit word at the locked price [fx-lock-moved]
// CHECK-DAG: error: the price of 'sat::x' must move
// CHECK: exit: 1
// RUN: %fxscale analyze %t/k.cpp --format json -- | python3 -c "import json,sys; d={v['name']: v for v in json.load(sys.stdin)['values']}; o=d['sat::out']; print(o['fixed_range'], o['error'] < 1e-7)" | FileCheck %s --check-prefix=OUT
// OUT: [-1.0000000{{[0-9]*}}, 1.0000000{{[0-9]*}}] True
#include "fx/annotate.h"
FX_KERNEL double sat(double x FX_RANGE(-2, 2)) {
  double u = 4 * x;
  double out;
  if (u > 1)
    out = 1;
  else if (u < -1)
    out = -1;
  else
    out = u;
  return out;
}
