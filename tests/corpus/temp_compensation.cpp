// Temperature compensation of a piezoresistive pressure sensor:
// p = (p_raw - offset(dT)) * span(dT), dT = T - 25 C, with a quadratic offset
// and a cubic span correction fitted in the climatic-chamber characterisation.
// Ranges: p_raw is the uncompensated reading, 0..1.2 bar (1.1 bar full scale
// plus margin); T comes from a TMP102-class die sensor, 0.0625 C per LSB
// (FX_PRICE), operating range -40..+85 C. Over that range offset(dT) is in
// [0.00035, 0.00359] bar and span(dT) in [0.98976, 1.00488] (both monotonic),
// so p lies in [-0.0036, 1.2055] bar.
#include "fx/annotate.h"

FX_KERNEL double pressure_temp_comp(double p_raw FX_RANGE(0.0, 1.2),
                                    double temp FX_RANGE(-40.0, 85.0) FX_PRICE(0.0625))
    FX_RANGE(-0.004, 1.21)
{
    const double t0 = 25.0;
    const double o0 = 1.2e-3;     // bar
    const double o1 = -2.5e-5;    // bar/C
    const double o2 = 1.8e-7;     // bar/C^2
    const double s1 = 1.1e-4;     // 1/C
    const double s2 = -6.0e-7;    // 1/C^2
    const double s3 = 2.0e-9;     // 1/C^3

    double dT = temp - t0;
    double offset = o0 + dT * (o1 + dT * o2);
    double span = 1.0 + dT * (s1 + dT * (s2 + dT * s3));
    return (p_raw - offset) * span;
}
