// Found by tests/fuzz/fxfuzz.py (seed 1000013), kept as generated: a saturation fmin(fmax(...)) decided by the exact ranges alone (State::s off by 3e9 LSB, an overflow).
// RUN: %exitcode %fxscale verify %s --trials=200 -- -std=c++17 2>&1 | FileCheck %s
// CHECK: verify: clean
// CHECK: exit: 0
#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(1.111206987346343, 11.11206987346343) FX_PRICE(3.0);
  double f1 FX_RANGE(0.0, 0.00013420961494305382);
  double f2 FX_RANGE(0.0, 0.26498739276101374) FX_PRICE(2.5e-7);
  double v[4] FX_RANGE(0.011849194264363457, 0.11849194264363457);
};
struct State {
  double s FX_RANGE(-0.00034118409148945226, 0.00034118409148945226);
  double hist[4] FX_RANGE(-0.00034118409148945226, 0.00034118409148945226);
};
double helper(double a FX_RANGE(0.0, 0.014457306464548035), double b) { return ((0.002584442265528716 * -3.3965347378151745e-06) - (b + b)); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-0.013800504414543495, 0.013800504414543495) FX_PRICE(0.03125), double x1 FX_RANGE(0.0, 424.1179914098858) FX_PRICE(3.0), double x2 FX_RANGE(-0.0017411668783686588, 0.0017411668783686588) FX_PRICE(3.0)) {
  double t0 = fabs((in.f0 * 1085.8740487652276));
  double t1 = fmin(st.s, x2);
  double t2 = st.s;
  double acc = 0.0;
  for (int i = 0; i < 4; ++i) {
    acc = acc + fabs((-0.5955156178106272 * in.f1));
    st.hist[i] = fmin(fmax(fmin((t1 - t0), (x1 - in.f1)), -0.00034118409148945226), 0.00034118409148945226);
  }
  st.s = fmin(fmax(((t2 * in.f2) + (in.f2 - t0)), -0.00034118409148945226), 0.00034118409148945226);
  return fmax(x0, (t2 * -296522.57784831483));
}
