// Alpha-beta tracker on a laser rangefinder (altitude above ground), 50 Hz,
// with a 2 m innovation gate for outlier rejection (dropouts read as far
// away or zero).
// Ranges: the rangefinder reports 0..40 m; the vehicle's climb/descent rate is
// limited to +/-10 m/s by the flight controller. The tracker state is clamped
// to the same physical limits.
#include <cmath>
#include "fx/annotate.h"

struct AlphaBetaState {
    double x FX_RANGE(0.0, 40.0);     // estimated height, m
    double v FX_RANGE(-10.0, 10.0);   // estimated vertical speed, m/s
};

FX_KERNEL void alpha_beta(double z FX_RANGE(0.0, 40.0), AlphaBetaState& s)
{
    const double dt = 0.02;
    const double alpha = 0.5;
    const double beta = 0.1;
    const double beta_dt = beta / dt;
    const double gate = 2.0;

    double xp = s.x + dt * s.v;
    double r = z - xp;
    if (fabs(r) < gate) {
        xp = xp + alpha * r;
        s.v = fmax(-10.0, fmin(10.0, s.v + beta_dt * r));
    }
    s.x = fmax(0.0, fmin(40.0, xp));
}
