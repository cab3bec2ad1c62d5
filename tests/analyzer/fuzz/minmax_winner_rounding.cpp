// Found by tests/fuzz/fxfuzz.py (seed 1000191), kept as generated: the winner of fmin/fmax is rounded to the result's price, which its error bound did not count (1.16 times the bound).
// RUN: %exitcode %fxscale verify %s --trials=200 -- -std=c++17 2>&1 | FileCheck %s
// CHECK: verify: clean
// CHECK: exit: 0
#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-0.009941407378811266, 0.009941407378811266);
  double f1 FX_RANGE(-0.019718461930736765, 0.019718461930736765);
  double v[3] FX_RANGE(-68.28963150398141, 68.28963150398141);
};
struct State {
  double s FX_RANGE(-0.03503600815133685, 0.03503600815133685);
  double hist[3] FX_RANGE(-0.03503600815133685, 0.03503600815133685);
};
double helper(double a FX_RANGE(-1.6811375309184282, 1.6811375309184282), double b) { return (56.733467461705935 + b); }
FX_KERNEL double k(const Vec &in, Vec &out, State &st, double x0 FX_RANGE(-1905.341871304684, 1905.341871304684)) {
  double t0 = (fmin((0.15456682990706308 / (fabs(in.f1) + 0.2603841246638335)), st.s) / (fabs(st.s) + 19.087440603913958));
  double t1 = (-((in.f1 + -9.876769660487342e-05)));
  double t2 = (((x0 + st.s) + (-77.92273459010912 + x0)) * ((in.f1 - in.f0) * cos(fmin(fmax(st.s, -3.0), 3.0))));
  double t3 = t1;
  double acc = 0.0;
  for (int i = 0; i < 3; ++i) {
    acc = acc + (2.2466622901695656e-05 + 1.0362259161775104e-07);
    st.hist[i] = fmin(fmax((fmin(st.hist[i], t3) - in.f0), -0.03503600815133685), 0.03503600815133685);
  }
  double b = 0.0;
  if ((66.15072819457538 / (fabs(0.3005415763848244) + 0.5380427839159799)) < (5.3473980358093104e-08 - t3)) {
    b = ((t3 * t2) / (fabs(fabs(t3)) + 0.014691793866032221));
  } else {
    b = (sqrt(fabs(t0)) * t2);
  }
  double h = helper(fmin(fmax(acc, -1.6811375309184282), 1.6811375309184282), fmin(0.00048306664379133615, 1.0));
  st.s = fmin(fmax(t1, -0.03503600815133685), 0.03503600815133685);
  out.f0 = fmin(fmax(fmax(fabs(t2), (in.f1 >= (-(t0)) ? t3 : b)), -0.009941407378811266), 0.009941407378811266);
  out.f1 = fmin(fmax(((in.f0 * t3) + sqrt(fabs(b))), -0.019718461930736765), 0.019718461930736765);
  for (int j = 0; j < 3; ++j)
    out.v[j] = fmin(fmax(in.v[j] * 3.4599513213556317e-06, -68.28963150398141), 68.28963150398141);
  return (in.f0 * 3.0);
}
