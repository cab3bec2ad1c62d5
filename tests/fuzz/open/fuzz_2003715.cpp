#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-0.003412704386415817, 0.003412704386415817);
  double v[2] FX_RANGE(0.0, 13.171907680323919);
};
struct State {
  double s FX_RANGE(-542.1456238049226, 542.1456238049226);
  double hist[2] FX_RANGE(-542.1456238049226, 542.1456238049226);
};
double helper(double a FX_RANGE(0.0, 0.014369652246678773), double b) { return (a - b); }
FX_KERNEL double k(const Vec &in, Vec &out, State &st, double x0 FX_RANGE(10.169268561203857, 101.69268561203856) FX_PRICE(2.5e-7)) {
  double t0 = ((9889.454854460311 - x0) - fabs(-126941.83357397154));
  double t1 = ((2.8988611616726047e-06 + 23.36894629781631) * -3.5287771043573903e-06);
  double t2 = (fmax(t0, st.s) * (3.4681951274989103e-07 + t0));
  double acc = 0.0;
  for (int i = 0; i < 2; ++i) {
    acc = acc + ((t2 + st.s) * (t2 - x0));
    st.hist[i] = fmin(fmax(((-0.004957299982716508 + in.v[i]) + (-129478.68882710324 - 2.931988751236128e-07)), -542.1456238049226), 542.1456238049226);
  }
  double b = 0.0;
  if ((6.974979508137067 + t0) >= acc) {
    b = ((st.s * acc) - (t1 * t0));
  } else {
    b = (acc * (x0 + x0));
  }
  double h = helper(fmin(fmax((-0.0032407525118278856 + t2), 0.0), 0.014369652246678773), t0);
  st.s = fmin(fmax(sqrt(fabs((in.f0 + 469884.94146456406))), -542.1456238049226), 542.1456238049226);
  out.f0 = fmin(fmax(sqrt(fabs((-0.008377482664132286 - in.f0))), -0.003412704386415817), 0.003412704386415817);
  for (int j = 0; j < 2; ++j)
    out.v[j] = fmin(fmax(in.v[j] * -4828.146004735814, 0.0), 13.171907680323919);
  return (x0 + in.f0);
}
