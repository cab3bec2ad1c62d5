// Biquad IIR, direct form II transposed: 2nd-order Butterworth high-pass,
// fc = fs/10, removing drift from a normalised vibration-sensor channel.
// Ranges: input is ADC full scale, [-1, 1]. The L1 norm of the impulse
// response is about 1.742, so the output is saturated at +/-1.8 (inactive from
// rest). With |y| <= 1.8 the state bounds follow from the update equations:
// |s2| <= |b2| + a2 * 1.8 = 1.382 -> 1.4, |s1| <= |b1| + |a1| * 1.8 + 1.4 = 4.74 -> 4.8.
#include <cmath>
#include "fx/annotate.h"

struct BiquadDf2tState {
    double s1 FX_RANGE(-4.8, 4.8);
    double s2 FX_RANGE(-1.4, 1.4);
};

FX_KERNEL double biquad_df2t(double x FX_RANGE(-1.0, 1.0), BiquadDf2tState& s)
    FX_RANGE(-1.8, 1.8)
{
    const double b0 = 0.63894553;
    const double b1 = -1.27789105;
    const double b2 = 0.63894553;
    const double a1 = -1.14298050;
    const double a2 = 0.41280160;

    double y = fmax(-1.8, fmin(1.8, b0 * x + s.s1));
    s.s1 = b1 * x - a1 * y + s.s2;
    s.s2 = b2 * x - a2 * y;
    return y;
}
