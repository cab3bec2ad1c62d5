// Biquad IIR, direct form I: 2nd-order Butterworth low-pass, fc = fs/10
// (100 Hz at 1 kHz), anti-vibration filter on one accelerometer axis.
// Ranges: input is the +/-2 g channel, +/-20 m/s^2. The L1 norm of the impulse
// response is about 1.105, so from rest the output stays within +/-22.1; the
// accumulator saturates at +/-24 as on the DSP, which makes +/-24 an invariant
// of the output history (never active in normal operation).
#include <cmath>
#include "fx/annotate.h"

struct BiquadDf1State {
    double x1 FX_RANGE(-20.0, 20.0);   // x[n-1]
    double x2 FX_RANGE(-20.0, 20.0);   // x[n-2]
    double y1 FX_RANGE(-24.0, 24.0);   // y[n-1]
    double y2 FX_RANGE(-24.0, 24.0);   // y[n-2]
};

FX_KERNEL double biquad_df1(double x FX_RANGE(-20.0, 20.0), BiquadDf1State& s)
    FX_RANGE(-24.0, 24.0)
{
    const double b0 = 0.06745527;
    const double b1 = 0.13491055;
    const double b2 = 0.06745527;
    const double a1 = -1.14298050;
    const double a2 = 0.41280160;

    double y = b0 * x + b1 * s.x1 + b2 * s.x2 - a1 * s.y1 - a2 * s.y2;
    y = fmax(-24.0, fmin(24.0, y));

    s.x2 = s.x1;
    s.x1 = x;
    s.y2 = s.y1;
    s.y1 = y;
    return y;
}
