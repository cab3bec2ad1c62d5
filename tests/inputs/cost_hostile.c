/* cost_hostile.c: C that fxscale emit never writes: a loop without constant bounds. */
#include "fx_runtime.h"

int32_t sum(const int32_t *x, int32_t n);
int32_t sum(const int32_t *x, int32_t n) {
  int32_t s = 0;
  for (int32_t i = 0; i < n; i += 1)
    s = fx_add(s, x[i]);
  return s;
}
