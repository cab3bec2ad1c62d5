// A finding's note names an operand as the source spells it: 's.x1', 't[2]', 'w[k].y'. It
// named the variable alone ('s', "'s…'" in a terminal that shows the ellipsis), which a
// reviewer cannot tell from the struct (a newcomer's trial).
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s
// CHECK: operand_names.cpp:16:10: warning: the left operand of '+' loses 6 bits
// CHECK: note: 's.x1' has range [-0.1, 0.1] at price 2^-34
// CHECK: operand_names.cpp:19:10: warning: the left operand of '+' loses
// CHECK: note: 't[2]' has range
// CHECK: operand_names.cpp:24:10: warning: the left operand of '+' loses
// CHECK: note: 'w[k].y' has range
// CHECK: exit: 0
#include "fx/annotate.h"
struct Kf { double x1 FX_RANGE(-0.1, 0.1); };
struct P { double y FX_RANGE(-0.1, 0.1); };
FX_KERNEL double f(Kf &s, double k FX_RANGE(0.0, 1.0), double e FX_RANGE(-6.4, 6.4)) {
  return s.x1 + k * e;
}
FX_KERNEL double g(const double (&t)[3] FX_RANGE(-0.1, 0.1), double e FX_RANGE(-6.4, 6.4)) {
  return t[2] + e;
}
FX_KERNEL double h(const P (&w)[2], double e FX_RANGE(-6.4, 6.4)) {
  double a = 0;
  for (int k = 0; k < 2; ++k)
    a += w[k].y + e;
  return a;
}
