// A return inside a branch the fixed-point code may decide otherwise (its condition's
// operands' errors reach across the boundary): the two codes may leave the function at
// different returns. The result's bound was infinite (exit 0, no finding; verify compared
// against nothing), and a state cell written before such a return and again after it kept the
// bound of one path (Rl::y: 4.2e-09) while the fixed-point code left 1 where the exact one
// went on to 4.5 (verify on inputs just past 100: 3.5 off, "4 values above their bound").
// Now each is bounded by the spread of the values the paths leave (range/Interp.cpp,
// end_flips): 4.69 for clip_hi near 100 (as the same kernel written with a local). Rl::y's
// bound is 10, its whole range: between the if and the store after it, the fixed-point code
// may hold 1 where the exact one holds the entry's value, and a value's bound covers every
// value it holds (Interp::carry_spread). Found by a newcomer's trial (clip_hi) and by its review
// (Rl::y).
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze %t/early.cpp --format table -- 2>/dev/null | FileCheck %s
// CHECK: | `Rl::y` | [-5, 5] | proven | {{.*}} | 10.0000{{[0-9]*}} | interval |
// CHECK: | `clip_hi::return` | [-150, 100] | proven | {{.*}} | 4.6875{{[0-9]*}} | interval |
// CHECK: | `early::return` | {{.*}} | {{0\.[0-9]+}} | interval |
// Inputs a fraction of an LSB past 100 (the real value over it, the quantised one not):
// the codes leave at different returns, and every difference stays within its bound.
// RUN: %exitcode %fxscale verify %t/early.cpp --inputs %t/past.csv -- 2>&1 | FileCheck %s --check-prefix=PAST
// PAST: | `clip_hi` | 4 | 4 | 0 |
// PAST: | `early` | 12 | 24 | 0 | {{[^|]*}} | {{[^|]*}} | 3.5 |
// PAST: verify: clean
// PAST: exit: 0
//--- early.cpp
#include "fx/annotate.h"
FX_KERNEL double clip_hi(double u FX_RANGE(-150.0, 150.0)) {
  if (u > 100.0)
    return 100.0;
  return u;
}
struct Rl {
  double y FX_RANGE(-5.0, 5.0);
};
FX_KERNEL double early(Rl &s, double u FX_RANGE(-150.0, 150.0), double v FX_RANGE(-1.0, 1.0)) {
  if (u > 100.0) {
    s.y = 1.0;
    if (v > 0.0)
      return 1.0;
  }
  s.y = 5.0 * v;
  return u * 0.01;
}
//--- past.csv
kernel,clip_hi::u,early::u,early::v,Rl::y
clip_hi,100.00000003576278,,,
clip_hi,100.00000005364419,,,
clip_hi,99.999999964237219,,,
clip_hi,100.00000015497207,,,
early,,100.00000003576278,0.5,0
early,,100.00000003576278,-0.5,0
early,,100.00000003576278,0.9,0
early,,100.00000005364419,0.5,0
early,,100.00000005364419,-0.5,0
early,,100.00000005364419,0.9,0
early,,99.999999964237219,0.5,0
early,,99.999999964237219,-0.5,0
early,,99.999999964237219,0.9,0
early,,100.00000015497207,0.5,0
early,,100.00000015497207,-0.5,0
early,,100.00000015497207,0.9,0
