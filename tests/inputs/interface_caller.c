/* interface_caller.c: calls the kernel emitted from tests/analyzer/emit/interface.cpp through its header's interface
 * only (prices, to_raw, from_raw), and compares with the same computation in double. */
#include "interface_fx.h"

#include <math.h>
#include <stdio.h>

int main(void) {
  const double u = 0.61, w[3] = {4.2, -3.3, 1.7}, y0 = -2.9;
  int32_t rw[3], rout = 0;
  struct Filt f;
  int i;
  double out, y, ret, fout, fy, fret;
  for (i = 0; i < 3; ++i)
    rw[i] = gain_w_to_raw(w[i]);
  f.y = Filt_y_to_raw(y0);
  fret = gain_return_from_raw(gain(gain_u_to_raw(u), (const int32_t(*)[3])rw, &rout, &f));
  fout = gain_out_from_raw(rout);
  fy = Filt_y_from_raw(f.y);
  /* the float computation on the values the raw words hold */
  {
    const double uq = gain_u_from_raw(gain_u_to_raw(u)), y0q = Filt_y_from_raw(Filt_y_to_raw(y0));
    double wq[3];
    for (i = 0; i < 3; ++i)
      wq[i] = gain_w_from_raw(rw[i]);
    out = 0.3 * uq * wq[0] + 0.25 * wq[1] - 0.125 * wq[2];
    y = 0.5 * y0q + 0.5 * uq;
    ret = out + y;
  }
  printf("raw of +0.7 LSB: %d, of -0.7 LSB: %d, of 2.5 LSB: %d\n", (int)gain_u_to_raw(0.7 * FX_PRICE_gain_u),
         (int)gain_u_to_raw(-0.7 * FX_PRICE_gain_u), (int)gain_u_to_raw(2.5 * FX_PRICE_gain_u));
  printf("result within 1e-6 of float: %s, out within 1e-6: %s, Filt::y within 1e-6: %s\n",
         fabs(fret - ret) < 1e-6 ? "yes" : "no", fabs(fout - out) < 1e-6 ? "yes" : "no",
         fabs(fy - y) < 1e-6 ? "yes" : "no");
  return 0;
}
