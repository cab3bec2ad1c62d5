#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(0.0, 0.04461805288272019);
  double f1 FX_RANGE(-59.0644979947158, 59.0644979947158) FX_PRICE(2.5e-7);
  double f2 FX_RANGE(115.29545589680708, 1152.9545589680708) FX_PRICE(1.52587890625e-05);
  double v[2] FX_RANGE(0.32748163398218444, 3.2748163398218444);
};
struct State {
  double s FX_RANGE(0.0, 2.3507996350917484);
  double hist[2] FX_RANGE(0.0, 2.3507996350917484);
};
double helper(double a FX_RANGE(-323.1307062888733, 323.1307062888733), double b) { return fmax((1.566322962530642e-05 * a), (b - b)); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(0.0, 219.04018716437838), double x1 FX_RANGE(0.0, 3962.844893380531) FX_PRICE(4.0)) {
  double t0 = (in.f0 * in.f0);
  st.s = fmin(fmax(((x1 - 0.1) + fabs(-2.7848025981202498e-06)), 0.0), 2.3507996350917484);
  return in.f1;
}
