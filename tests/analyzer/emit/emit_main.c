/* emit_main.c: runs the code emitted from emit.cpp against the same computation in double. */
#include "emit_fx.h"
#include "fx_convert.h"

#include <math.h>
#include <stdio.h>

int main(void) {
  struct Acc a = {0, {0, 0, 0}};
  double sum = 0, w[3] = {0, 0, 0}, ret = 0, fx_ret = 0;
  int i, n;
  for (n = 1; n <= 100; ++n) {
    const double x = sin(0.1 * n);
    const int32_t raw = fx_from_double(x, 9.3132257461547852e-10);
    const double xq = raw * 9.3132257461547852e-10;
    for (i = 0; i < 3; ++i)
      w[i] = 0.5 * w[i] + 0.25 * xq;
    sum = fmin(fmax(sum + w[0] * xq, -8.0), 8.0);
    ret = sum / 8.0;
    fx_ret = fx_to_double(step(&a, raw), 9.3132257461547852e-10);
  }
  printf("fixed point:\nstep 100: %.9f (float %.9f), difference below 1e-6: %s\n", fx_ret, ret,
         fabs(fx_ret - ret) < 1e-6 ? "yes" : "no");
  return 0;
}
