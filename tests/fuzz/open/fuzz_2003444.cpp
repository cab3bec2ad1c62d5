#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(0.0, 92.00043227209) FX_PRICE(2.5e-7);
  double f1 FX_RANGE(0.0, 545.2794475906502);
  double f2 FX_RANGE(-0.010884961541906579, 0.010884961541906579);
  double v[4] FX_RANGE(0.0, 0.23678773547537546);
};
struct State {
  double s FX_RANGE(-1757.3713179370664, 1757.3713179370664);
  double hist[4] FX_RANGE(-1757.3713179370664, 1757.3713179370664);
};
double helper(double a FX_RANGE(0.0, 127.4046411609007), double b) { return (-((a + a))); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-0.03447403865632407, 0.03447403865632407) FX_PRICE(0.25), double x1 FX_RANGE(0.0, 13.332146681509538) FX_PRICE(0.03125)) {
  double t0 = in.f1;
  double t1 = (st.s + 0.5);
  double t2 = cos(fmin(fmax(x0, -3.0), 3.0));
  double t3 = t2;
  double acc = 0.0;
  for (int i = 0; i < 4; ++i) {
    acc = acc + 2.0;
    st.hist[i] = fmin(fmax(in.v[i], -1757.3713179370664), 1757.3713179370664);
  }
  st.s = fmin(fmax(in.f0, -1757.3713179370664), 1757.3713179370664);
  return ((200.34165926960443 - 0.5) - x0);
}
