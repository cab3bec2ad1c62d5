// main.cpp: the emitted fixed-point filter against the float original it came from, on a
// noisy step. Exit 1 when they differ by more than the error the price sheet allows.
#include "lowpass_fx.h" // the emitted C: struct LowPass with raw fields, lowpass_step

#include <cmath>
#include <cstdio>

namespace flt { // the float original (lowpass.cpp, compiled as C++)
struct LowPass {
  double y;
};
void lowpass_step(LowPass &s, double u);
} // namespace flt

int main() {
  LowPass fixed = {LowPass_y_to_raw(0.0)};
  flt::LowPass ref = {0.0};
  double worst = 0;
  unsigned noise = 12345;
  for (int i = 0; i < 200; ++i) {
    noise = noise * 1103515245u + 12345u;
    const double u = (i < 20 ? -3.0 : 7.5) + 0.5 * ((noise >> 16) / 65536.0 - 0.5);
    lowpass_step(&fixed, lowpass_step_u_to_raw(u));
    flt::lowpass_step(ref, u);
    worst = std::fmax(worst, std::fabs(LowPass_y_from_raw(fixed.y) - ref.y));
  }
  std::printf("lowpass: y = %.9f V (float %.9f V), largest difference %.3g V over 200 samples\n",
              LowPass_y_from_raw(fixed.y), ref.y, worst);
  return worst < 1e-6 ? 0 : 1;
}
