// An FX_RANGE on a stored value that inputs inside the annotated box break is an error
// naming those inputs (it used to be fx-unproven-range, "assumed", and the emitted code
// saturated for valid inputs); verify --inputs replays them. An annotation the analysis
// cannot prove but no search breaks stays a warning, and so does an fx::range assumption.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s
// RUN: printf 'kernel,m::a,m::b\nm,-40000,-40000\n' > %t.csv
// RUN: %exitcode %fxscale verify %s --kernels=m --inputs %t.csv -- 2>/dev/null | FileCheck %s --check-prefix=REPLAY
#include "fx/annotate.h"
#include <cmath>

FX_KERNEL double m(double a FX_RANGE(-40000, 40000), double b FX_RANGE(-40000, 40000)) {
  double p FX_RANGE(-1000, 1000) = a * b;
  return p;
}
// CHECK: refuted.cpp:[[@LINE-3]]:10: error: 'm::p' leaves its annotation [-1000, 1000]: it is 1600000000 when m is called with m::a = -40000, m::b = -40000 [fx-refuted-range]
// CHECK: note: replay: a CSV for fxscale verify --inputs: 'kernel,m::a,m::b' / 'm,-40000,-40000'

// 2 sin x cos x = sin 2x stays in [-1, 1], but intervals see [-1.68, 1.68]: unproven, and no
// search breaks it
FX_KERNEL double sc(double x FX_RANGE(-1, 1)) {
  double s FX_RANGE(-1, 1) = 2 * sin(x) * cos(x);
  return s;
}
// CHECK: refuted.cpp:[[@LINE-3]]:10: warning: cannot prove 'sc::s' stays inside the annotation [-1, 1]
// An int counter at the top of int's range: the stored value leaves it by 1, which no
// rounding explains (integer arithmetic is exact), and c.n + 1 would overflow int in the
// emitted C. It was a warning ("the values reach the bound exactly, which the analysis'
// outward rounding cannot prove"), exit 0, and emit wrote the undefined addition.
struct Counter {
  int n FX_RANGE(0, 2147483647);
};
FX_KERNEL void tick(Counter &c) { c.n = c.n + 1; }
// CHECK: refuted.cpp:[[@LINE-1]]:39: error: 'Counter::n' leaves its annotation [0, 2147483647]: it is 2147483648 when tick is called with Counter::n = 2147483647 [fx-refuted-range]
// Two stores of one value, one leaving its annotation above and the other below: each is
// shown the inputs that break it on its own side. Both named the one witness found first for
// the value (-100.5, with u = -150, with which the first store never runs). From a newcomer's
// trial.
struct Rl {
  double y FX_RANGE(-100.0, 100.0);
};
FX_KERNEL void limit(Rl &s, double u FX_RANGE(-150.0, 150.0)) {
  if (u > s.y) {
    s.y = s.y + 0.5;
    if (s.y > 100.0)
      s.y = 100.0;
    return;
  }
  s.y = s.y - 0.5;
  if (s.y < -100.0)
    s.y = -100.0;
}
// CHECK: refuted.cpp:[[@LINE-9]]:9: error: 'Rl::y' leaves its annotation [-100, 100]: it is 100.5 when limit is called with Rl::y = 100, limit::u = 150 [fx-refuted-range]
// CHECK: refuted.cpp:[[@LINE-5]]:7: error: 'Rl::y' leaves its annotation [-100, 100]: it is -100.5 when limit is called with Rl::y = -100, limit::u = -150 [fx-refuted-range]
FX_KERNEL double as(double x FX_RANGE(-1, 1)) { return fx::range(x * 3, -1, 1); }
// CHECK: refuted.cpp:[[@LINE-1]]:56: warning: fx::range assumption not proven
// CHECK: exit: 1
// The replayed call: the emitted code saturates (an overflow), far from the float result.
// REPLAY: | `m` | 1 | 1 | 1 |
// REPLAY-SAME: | 1.6e+09 | 0 | 1 | 0 / 0 |
// REPLAY: verify: FAILED
// REPLAY: exit: 1
