#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(0.0, 0.0017241240271135309);
  double f1 FX_RANGE(0.0, 88.7100322018561) FX_PRICE(2.5e-7);
  double f2 FX_RANGE(-0.028714466403248123, 0.028714466403248123) FX_PRICE(1.0 / 1024);
  double v[3] FX_RANGE(-0.0006478151660819854, 0.0006478151660819854);
};
struct State {
  double s FX_RANGE(6.119756167324212, 61.19756167324212);
  double hist[3] FX_RANGE(6.119756167324212, 61.19756167324212);
};
double helper(double a FX_RANGE(8.398788295293635e-05, 0.0008398788295293633), double b) { return sin(fmin(fmax(fmax(b, 953.3333876997875), -3.0), 3.0)); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(-0.0019434539402523523, 0.0019434539402523523), double x1 FX_RANGE(0.0, 0.054652200928263006)) {
  double t0 = (-(in.f1));
  double t1 = (x0 / (fabs(x1) + 9.91618771155241));
  double t2 = ((fabs(1.720606502204216e-07) + cos(fmin(fmax(in.f0, -3.0), 3.0))) - (cos(fmin(fmax(t0, -3.0), 3.0)) < fmax(-5.0892329528527805e-06, t0) ? (in.f1 - st.s) : sin(fmin(fmax(x1, -3.0), 3.0))));
  double t3 = ((((in.f1 * 6.043233682731107) > (1.0 - in.f2) ? in.f0 : in.f1) >= (-(in.f0)) ? in.f0 : t0) + (st.s - 25371.821124210248));
  double b = 0.0;
  if ((64.07229399259622 * st.s) < (t1 * t2)) {
    b = in.f0;
  } else {
    b = (t1 * (x0 * in.f1));
  }
  st.s = fmin(fmax(fmax((-(t3)), cos(fmin(fmax(t0, -3.0), 3.0))), 6.119756167324212), 61.19756167324212);
  return t0;
}
