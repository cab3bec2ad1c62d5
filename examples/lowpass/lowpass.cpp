// lowpass.cpp: a first-order low-pass filter of a sensor reading, written in float with the
// ranges the sensor guarantees. fxscale turns it into scaled integer C at build time
// (CMakeLists.txt: fxscale_add_kernels).
#include "fx/annotate.h"

struct LowPass {
  double y FX_RANGE(-10.0, 10.0); // the filtered reading, volts
};

constexpr double kAlpha = 0.125; // smoothing factor: about 8 samples of memory

FX_KERNEL void lowpass_step(LowPass &s, double u FX_RANGE(-10.0, 10.0)) {
  s.y = (1.0 - kAlpha) * s.y + kAlpha * u;
}
