/* cost_unit.c: C in the form fxscale emit writes, written by hand with known counts
 * (tests/analyzer/cost/cost_c.cpp). */
#include "fx_runtime.h"

static int32_t tbl[4];

int32_t helper(int32_t a);
int32_t helper(int32_t a) { return fx_mul(a, a, 3); }

int32_t k(const int32_t *x, int32_t y);
int32_t k(const int32_t *x, int32_t y) {
  int32_t s = 0;
  for (int32_t i = 0; i < 4; i += 1) {
    s = fx_add(s, fx_rescale(x[i], -20, -18));
  }
  if (y > 0) {
    s = fx_sub(s, helper(y));
  } else {
    tbl[0] = s;
  }
  return s;
}

/* an early return: what follows runs on the other path only */
int32_t early(int32_t y);
int32_t early(int32_t y) {
  if (y < 0) {
    return 0;
  }
  return fx_mul(y, y, 2);
}

#ifdef COST_MAIN
#include <stdio.h>
int main(void) {
  const int32_t x[4] = {1, 2, 3, 4};
  int i, y;
  for (y = -1; y <= 1; y += 2) {
    for (i = 0; i < fx_op_calls_n; ++i)
      fx_op_calls[i] = 0;
    (void)k(x, y);
    printf("y=%d", y);
    for (i = 0; i < fx_op_calls_n; ++i)
      if (fx_op_calls[i])
        printf(" %s=%llu", fx_op_names[i], fx_op_calls[i]);
    printf("\n");
  }
  return 0;
}
#endif
