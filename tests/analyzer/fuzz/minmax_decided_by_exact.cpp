// Found by tests/fuzz/fxfuzz.py (seed 1000071), kept as generated: fmax(v, 0) with v < 0 exactly was taken as 0 with no error, but v's fixed value could be positive (its error is large): min/max are decided only when the fixed values are ordered too (State::s was 2e6 LSB off).
// RUN: %exitcode %fxscale verify %s --trials=200 -- -std=c++17 2>&1 | FileCheck %s
// CHECK: verify: clean
// CHECK: exit: 0
#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-304.43809967549095, 304.43809967549095);
  double f1 FX_RANGE(-4511.691619625819, 4511.691619625819) FX_PRICE(0.0005);
  double f2 FX_RANGE(0.0, 2.1323288494253756) FX_PRICE(3.814697265625e-06);
  double v[3] FX_RANGE(0.004779592992536469, 0.04779592992536469);
};
struct State {
  double s FX_RANGE(0.0, 0.0009663050162315291);
  double hist[3] FX_RANGE(0.0, 0.0009663050162315291);
};
double helper(double a FX_RANGE(0.012459129988925432, 0.12459129988925431), double b) { return (fmax(a, a) + (a * a)); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-0.9302195385514019, 0.9302195385514019) FX_PRICE(0.03125), double x1 FX_RANGE(-4666.912532736409, 4666.912532736409) FX_PRICE(3.0), double x2 FX_RANGE(-0.0013747025440266054, 0.0013747025440266054)) {
  double t0 = in.f0;
  double t1 = t0;
  double t2 = (0.5 * t0);
  double t3 = 1243.0605108375917;
  double acc = 0.0;
  for (int i = 0; i < 3; ++i) {
    acc = acc + ((x0 + t1) <= fmin(in.v[i], st.s) ? (in.v[i] + x2) : (563158.4512229603 * in.f1));
    st.hist[i] = fmin(fmax((-(x1)), 0.0), 0.0009663050162315291);
  }
  double b = 0.0;
  if ((acc / (fabs(1.0) + 12.46714005212026)) < (t2 - -1261.1947911079094)) {
    b = (fabs(3.0) - (in.f0 * x0));
  } else {
    b = ((x2 + t1) / (fabs((t3 + x1)) + 1.0784820486878226));
  }
  double h = helper(fmin(fmax(acc, 0.012459129988925432), 0.12459129988925431), (b + st.s));
  st.s = fmin(fmax(fmin((x2 - h), (st.s - -21726.935775724105)), 0.0), 0.0009663050162315291);
  return ((t2 * t0) / (fabs((x1 * -0.07576675266935735)) + 0.36599092817985707));
}
