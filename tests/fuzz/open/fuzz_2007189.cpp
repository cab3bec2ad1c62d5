#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(0.0, 127.68359882451132);
  double f1 FX_RANGE(0.0, 673.4211880908608);
  double f2 FX_RANGE(0.0, 93.83054794176775) FX_PRICE(2.5e-7);
  double v[3] FX_RANGE(-0.17185123253615356, 0.17185123253615356);
};
struct State {
  double s FX_RANGE(-732.0416891094081, 732.0416891094081);
  double hist[3] FX_RANGE(-732.0416891094081, 732.0416891094081);
};
double helper(double a FX_RANGE(-0.0009546379380296617, 0.0009546379380296617), double b) { return (-2.5026703015411235e-07 - 1.0959000930426617); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-11.244540767870237, 11.244540767870237), double x1 FX_RANGE(-0.004213480456768217, 0.004213480456768217), double x2 FX_RANGE(0.0, 0.49647344273439065) FX_PRICE(0.125)) {
  double t0 = fmin(((-3.5747783968573e-08 * in.f2) + in.f2), sin(fmin(fmax(-4.97513123028151e-05, -3.0), 3.0)));
  double t1 = 119209.61234780274;
  double t2 = ((-(in.f0)) * (in.f1 - -1.7237643449111952e-07));
  double t3 = (in.f0 - in.f1);
  double acc = 0.0;
  for (int i = 0; i < 3; ++i) {
    acc = acc + x2;
    st.hist[i] = fmin(fmax(fmax(fabs(x1), in.f2), -732.0416891094081), 732.0416891094081);
  }
  st.s = fmin(fmax((sqrt(fabs(419.81816081928565)) * t0), -732.0416891094081), 732.0416891094081);
  return ((t1 - in.f2) + 0.5);
}
