// 8-sample moving average (boxcar) on a motor phase-current channel, 10 kHz,
// used for the over-current monitor.
// Ranges: 12-bit bipolar ADC, 1/64 A per LSB (FX_PRICE), i.e. +/-32 A full
// scale; the Hall sensor itself saturates at +/-25 A, so samples, the history
// buffer and the mean all lie in [-25, 25] A.
#include "fx/annotate.h"

struct MovingAverage8 {
    double buf[8] FX_RANGE(-25.0, 25.0);   // newest sample in buf[0]
};

FX_KERNEL double moving_average(double x FX_RANGE(-25.0, 25.0) FX_PRICE(1.0 / 64),
                                MovingAverage8& s) FX_RANGE(-25.0, 25.0)
{
    const int n = 8;
    const double inv_n = 1.0 / 8.0;

    for (int i = 0; i < n - 1; ++i) {
        s.buf[n - 1 - i] = s.buf[n - 2 - i];
    }
    s.buf[0] = x;

    double acc = 0.0;
    for (int i = 0; i < n; ++i) {
        acc += s.buf[i];
    }
    return acc * inv_n;
}
