// 9-tap linear-phase FIR low-pass (windowed sinc, Hamming, fc = 0.1 fs,
// normalised to unity DC gain) on a pitot differential-pressure sensor, 100 Hz.
// Ranges: the sensor reads -50..2000 Pa (2000 Pa ~ 57 m/s airspeed; small
// negative readings occur on the ground in wind). All taps are positive and
// sum to 0.999999 (rounded down), so the output stays within the input range.
// The symmetric taps are folded: h[i] multiplies buf[i] + buf[8 - i].
#include "fx/annotate.h"

struct Fir9State {
    double buf[9] FX_RANGE(-50.0, 2000.0);   // Pa, newest in buf[0]
};

FX_KERNEL double fir_symmetric(double x FX_RANGE(-50.0, 2000.0), Fir9State& s)
    FX_RANGE(-50.0, 2000.0)
{
    const double h[5] = {0.005070, 0.029359, 0.110743, 0.219340, 0.270975};

    for (int i = 0; i < 8; ++i) {
        s.buf[8 - i] = s.buf[7 - i];
    }
    s.buf[0] = x;

    double acc = h[4] * s.buf[4];
    for (int i = 0; i < 4; ++i) {
        acc += h[i] * (s.buf[i] + s.buf[8 - i]);
    }
    return acc;
}
