#include "fx/annotate.h"
#include <cmath>

struct Vec {
  double f0 FX_RANGE(-0.009440831067996005, 0.009440831067996005);
  double f1 FX_RANGE(0.0, 473.4573626502265) FX_PRICE(2.5e-7);
  double v[2] FX_RANGE(0.0, 4.716913518005531);
};
struct State {
  double s FX_RANGE(0.0, 0.00013888472566913796);
  double hist[2] FX_RANGE(0.0, 0.00013888472566913796);
};
double helper(double a FX_RANGE(0.0, 348.1300235808809), double b) { return ((-267.13525959444075 * a) - (-(b))); }
FX_KERNEL double k(const Vec &in, Vec &out, State &st, double x0 FX_RANGE(0.0, 0.28296747182212556) FX_PRICE(0.0001220703125), double x1 FX_RANGE(0.0, 0.05633366236269389), double x2 FX_RANGE(0.0, 1202.7049407502257) FX_PRICE(1.0 / 1024)) {
  double t0 = (0.25 + (0.4214412235839875 - x1));
  double t1 = sqrt(fabs((x2 + (3.181067036725283e-07 * x1))));
  double t2 = (((x2 + x1) + t0) + st.s);
  double acc = 0.0;
  for (int i = 0; i < 2; ++i) {
    acc = acc + t2;
    st.hist[i] = fmin(fmax((x0 - fmin(x2, st.hist[i])), 0.0), 0.00013888472566913796);
  }
  double b = 0.0;
  if ((0.25 + x2) < fmin(0.23959384795766808, 12422.86768866957)) {
    b = sqrt(fabs(t0));
  } else {
    b = t1;
  }
  st.s = fmin(fmax(sqrt(fabs(cos(fmin(fmax(t2, -3.0), 3.0)))), 0.0), 0.00013888472566913796);
  out.f0 = fmin(fmax(((170084.4639747739 - 90.42358928351862) - cos(fmin(fmax(in.f1, -3.0), 3.0))), -0.009440831067996005), 0.009440831067996005);
  out.f1 = fmin(fmax(t1, 0.0), 473.4573626502265);
  for (int j = 0; j < 2; ++j)
    out.v[j] = fmin(fmax(in.v[j] * 73351.22173819107, 0.0), 4.716913518005531);
  return in.f1;
}
