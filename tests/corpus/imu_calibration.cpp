// Accelerometer calibration: a = g0 * (I + E) * (raw - bias), where E holds the
// scale-factor errors (diagonal) and axis misalignments (off-diagonal) from
// the factory six-position tumble test.
// Ranges: raw samples come from a 16-bit ADC, +/-16 g full scale, 1/2048 g per
// LSB (FX_PRICE), so raw is in [-16, 16 - 1/2048]. Datasheet zero-g offset
// plus temperature drift: |bias| <= 0.25 g. |E_ij| <= 0.05 (5% scale error,
// < 3 deg misalignment). Output bound: 16.25 * (1 + 3 * 0.05) * 9.80665
// = 183.26 m/s^2.
#include "fx/annotate.h"

struct AccelRaw {
    double raw[3] FX_RANGE(-16.0, 15.99951171875) FX_PRICE(1.0 / 2048);   // g
};

struct AccelCal {
    double bias[3] FX_RANGE(-0.25, 0.25);   // g
    double E[3][3] FX_RANGE(-0.05, 0.05);   // scale-factor / misalignment matrix - I
};

struct AccelSI {
    double a[3] FX_RANGE(-183.3, 183.3);    // m/s^2
};

FX_KERNEL void accel_calibrate(const AccelRaw& in, const AccelCal& cal, AccelSI& out)
{
    const double g0 = 9.80665;

    double d[3];
    for (int i = 0; i < 3; ++i) {
        d[i] = in.raw[i] - cal.bias[i];
    }
    for (int i = 0; i < 3; ++i) {
        double acc = d[i];
        for (int j = 0; j < 3; ++j) {
            acc += cal.E[i][j] * d[j];
        }
        out.a[i] = g0 * acc;
    }
}
