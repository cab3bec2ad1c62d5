#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-0.3104676261632886, 0.3104676261632886) FX_PRICE(0.001);
  double f1 FX_RANGE(26.20165026192068, 262.0165026192068) FX_PRICE(3.0);
  double v[2] FX_RANGE(0.0, 0.1873358789343303);
};
struct State {
  double s FX_RANGE(-0.0015673990085219847, 0.0015673990085219847);
  double hist[2] FX_RANGE(-0.0015673990085219847, 0.0015673990085219847);
};
double helper(double a FX_RANGE(0.0, 720.0844887570382), double b) { return (b * (-(a))); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-0.36488189814382815, 0.36488189814382815), double x1 FX_RANGE(0.0, 84.08860228409556)) {
  double t0 = (-(st.s));
  double t1 = fmin((-(st.s)), in.f1);
  double t2 = (1.0 - fmax(-377173.2268954287, st.s));
  double t3 = (fmin((t2 - t2), (0.1 + x1)) + ((x1 + in.f1) * ((-(x0)) >= fmin(1.1319900325044909e-05, t2) ? x1 : t2)));
  double acc = 0.0;
  for (int i = 0; i < 2; ++i) {
    acc = acc + ((1.208531505879996e-08 - 0.0008335892302219704) < (t1 - 2.2723848085332362e-08) ? -0.0036355434552981874 : in.v[i]);
    st.hist[i] = fmin(fmax(((t3 * st.s) * (in.v[i] - st.hist[i])), -0.0015673990085219847), 0.0015673990085219847);
  }
  double h = helper(fmin(fmax(fabs(1044.592175430593), 0.0), 720.0844887570382), sqrt(fabs(t2)));
  st.s = fmin(fmax((sqrt(fabs(-9704.98958556127)) - t1), -0.0015673990085219847), 0.0015673990085219847);
  return t3;
}
