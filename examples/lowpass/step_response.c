/* step_response.c: the emitted filter used from plain C99, through the header's interface
 * (the price of each value and its to_raw / from_raw conversions), as target code would. */
#include "lowpass_fx.h"

#include <stdio.h>

int main(void) {
  struct LowPass s;
  int i;
  s.y = LowPass_y_to_raw(0.0);
  for (i = 0; i < 40; ++i)
    lowpass_step(&s, lowpass_step_u_to_raw(5.0));
  printf("step response after 40 samples: %.6f V (price of y: 2^%d V)\n", LowPass_y_from_raw(s.y), FX_EXP_LowPass_y);
  return LowPass_y_from_raw(s.y) > 4.9 && LowPass_y_from_raw(s.y) < 5.0 ? 0 : 1;
}
