// Found by tests/fuzz/fxfuzz.py (seed 1000065), kept as generated: fabs(t1) + 0.021 priced at 2^1 (t1 reaches 2.4e9) can be 0 in fixed point: the emitted division divided by zero (an overflow). Now an fx-domain error at the divisor.
// RUN: %exitcode %fxscale analyze %s -- -std=c++17 2>&1 | FileCheck %s
// CHECK: error: the divisor's range [0.0213513, 2.42707e+09] excludes zero, but at its price 2^1 its fixed-point value can be zero [0, 2.42707e+09] [fx-domain]
// CHECK: exit: 1
#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(0.0, 179.6304385399914);
  double v[4] FX_RANGE(-4223.064846877579, 4223.064846877579);
};
struct State {
  double s FX_RANGE(0.0, 0.36547794583666016);
  double hist[4] FX_RANGE(0.0, 0.36547794583666016);
};
double helper(double a FX_RANGE(-10.2232550411404, 10.2232550411404), double b) { return ((a * b) * sin(fmin(fmax(a, -3.0), 3.0))); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-1.8548522261132285, 1.8548522261132285) FX_PRICE(1.0)) {
  double t0 = ((-((602530.722347419 * st.s))) * 11021.524098220487);
  double t1 = (in.f0 + (sin(fmin(fmax(x0, -3.0), 3.0)) >= (-0.5252615696318914 - t0) ? in.f0 : t0));
  double acc = 0.0;
  for (int i = 0; i < 4; ++i) {
    acc = acc + (fabs(-0.42074090717452967) - (in.f0 / (fabs(t1) + 0.021351296955537044)));
    st.hist[i] = fmin(fmax(fmin((fmax(3882.602425215011, t0) > fmin(x0, 0.00021963176149428088) ? 2.203047800000707e-06 : in.f0), fmin(t1, in.f0)), 0.0), 0.36547794583666016);
  }
  double b = 0.0;
  if ((1.0 * t0) < cos(fmin(fmax(-0.0008011372323124703, -3.0), 3.0))) {
    b = ((1.9344063543966125e-08 * t0) * sin(fmin(fmax(t1, -3.0), 3.0)));
  } else {
    b = ((44623.53229277051 - in.f0) - (-(t1)));
  }
  st.s = fmin(fmax((-(acc)), 0.0), 0.36547794583666016);
  return ((t0 - x0) * cos(fmin(fmax(1.2064724042893315e-07, -3.0), 3.0)));
}
