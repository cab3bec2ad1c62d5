// Found by tests/fuzz/fxfuzz.py (seed 6000068, truncating target), kept as generated: the helper tab is called from an arm the exact values take (kT1) and from one only the fixed-point code takes (kT0, behind a comparison its truncation decides otherwise). Its sum s * t + c[i] was priced for the exact calls only (2^-31, |s| < 1): the plan narrows a stored value's fixed-point hull to its exact range, which lacked the flipped call's values (3.78), and the checked build counted overflows (27 in 300 trials). Now an expression and a store reached both ways hold the flipped arm's values too.
// RUN: %exitcode %fxscale verify %s --trials 300 --target=truncating -- -std=c++17 2>&1 | FileCheck %s
// CHECK: | `k` | 300 |
// CHECK: verify: clean
#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-1370.5118624149875, 1370.5118624149875);
  double f1 FX_RANGE(-3.0513423408495686, 3.0513423408495686) FX_PRICE(0.0005);
  double f2 FX_RANGE(-0.0005932370939111515, 0.0005932370939111515) FX_PRICE(3.0);
  double v[3] FX_RANGE(-0.00028399513111230644, 0.00028399513111230644);
};
struct State {
  double s FX_RANGE(-0.007975403710060943, 0.007975403710060943);
  double hist[3] FX_RANGE(-0.007975403710060943, 0.007975403710060943);
};
double helper(double a FX_RANGE(-376.3897768160964, 376.3897768160964), double b) { return ((a - b) + a); }
static const double kT0[2] = {3.776356033951061, -0.12482081949471757};
static const double kT1[2] = {-0.5501679740821483, -0.0050332931871005585};
static double tab(const double (&c)[2], double t) {
  double s = 0.0;
  for (int i = 1; i >= 0; --i)
    s = s * t + c[i];
  return s;
}
FX_KERNEL double k(const Vec &in, Vec &out, State &st, double x0 FX_RANGE(0.0, 8.25029188738585), double x1 FX_RANGE(0.0, 0.001333575191214255) FX_PRICE(3.0), double &o FX_RANGE(0.02661718146714381, 0.2661718146714381)) {
  double t0 = ((sqrt(fabs(5670.601098342581)) + (in.f0 / (fabs(in.f0) + 0.03104534759242169))) - -1.7079309380342569);
  double t1 = (sqrt(fabs(991.1431631794777)) + (st.s + 5.12859564384892e-07));
  double t2 = ((x0 * t1) < sqrt(fabs(in.f0)) ? (-(0.25)) : (9.166256980459899e-05 <= (in.f0 + in.f0) ? (x1 + in.f2) : (in.f0 - in.f1)));
  double t3 = ((st.s * 0.31868599703319317) + in.f1);
  double acc = 0.0;
  x1 = fmin(fmax((in.f0 * (st.s * x0)), 0.0), 0.001333575191214255);
  for (int i = 0; i < 3; ++i) {
    acc = acc + ((1.1575568546923295e-07 - in.f1) * (-(t1)));
    st.hist[i] = fmin(fmax(((x1 + in.f2) + (137081.45886019166 + -0.0036709971662572845)), -0.007975403710060943), 0.007975403710060943);
  }
  double b = 0.0;
  if ((-80000.63386145885 - x1) < (in.f0 / (fabs(t1) + 0.5910996691606628))) {
    b = (fabs(in.f1) + (st.s + -0.020105934409263893));
  } else {
    b = acc;
  }
  double h = helper(fmin(fmax((1.7135712152325475e-08 * st.s), -376.3897768160964), 376.3897768160964), fabs(in.f2));
  st.s = fmin(fmax(fmax((acc - -1.0057750563117068e-07), ((-0.12983958979493826 * acc) >= sqrt(fabs(in.f2)) ? t1 : b)), -0.007975403710060943), 0.007975403710060943);
  out.f0 = fmin(fmax((fabs(in.f2) + cos(fmin(fmax(acc, -3.0), 3.0))), -1370.5118624149875), 1370.5118624149875);
  out.f1 = fmin(fmax(((in.f1 + x1) + (0.0002633357386751677 * -0.00640311183886174)), -3.0513423408495686), 3.0513423408495686);
  out.f2 = fmin(fmax(((x0 - 2.0) + (x1 + in.f1)), -0.0005932370939111515), 0.0005932370939111515);
  for (int j = 0; j < 3; ++j)
    out.v[j] = fmin(fmax(in.v[j] * 33.7028207623065, -0.00028399513111230644), 0.00028399513111230644);
  o = fmin(fmax(((0.7759934399410309 * -58.474720339186) + in.f1), 0.02661718146714381), 0.2661718146714381);
  const double u = fmin(fmax((in.f2 * 116.75847575711097), -1.0), 1.0);
  const double p = (((1.0354714178436336e-06 - x0) < (st.s + h) ? 2529.783239645058 : 5.918796171742464e-07) < (in.f1 * -6.330846314320823e-08) ? tab(kT0, u) : tab(kT1, u));
  return fabs(b) + p;
}
