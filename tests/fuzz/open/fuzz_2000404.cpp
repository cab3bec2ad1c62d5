#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-0.00357222030989194, 0.00357222030989194) FX_PRICE(0.01);
  double v[2] FX_RANGE(3.6614815727547154, 36.61481572754715);
};
struct State {
  double s FX_RANGE(0.0, 0.0022658257599125963);
  double hist[2] FX_RANGE(0.0, 0.0022658257599125963);
};
double helper(double a FX_RANGE(0.0, 16.125086383090768), double b) { return (b + b); }
FX_KERNEL double k(const Vec &in, State &st, double x0 FX_RANGE(5.4154309370636826e-05, 0.0005415430937063682), double x1 FX_RANGE(0.0, 0.000879927734967672), double x2 FX_RANGE(0.0, 884.8328163596428) FX_PRICE(7.62939453125e-06)) {
  double t0 = (st.s * in.f0);
  double t1 = fmin(sqrt(fabs(in.f0)), (st.s - x1));
  double t2 = fabs(((t1 - 0.005104812372590328) - (x2 * 581014.6958593929)));
  double t3 = fmax(t0, x1);
  double h = helper(fmin(fmax(3.092469782530142e-08, 0.0), 16.125086383090768), 0.9044153604017146);
  st.s = fmin(fmax(((h > (-3.1638077783799288 + x0) ? t1 : t2) + (t2 <= (0.0006150528343037241 / (fabs(h) + 15.550792249149268)) ? x0 : h)), 0.0), 0.0022658257599125963);
  return (t0 + (in.f0 - h));
}
