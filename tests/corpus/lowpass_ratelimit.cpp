// Throttle command shaping for an electric propulsion unit, 100 Hz:
// first-order low-pass on the pilot's lever followed by a slew-rate limiter
// (full travel in no less than 0.5 s), with a reset input that snaps the
// filter to the lever (used on arming).
// Ranges: the lever is normalised to [0, 1]; reset is a flag, 0 or 1. The
// low-pass state is a convex combination of lever values and the limited
// output is clamped to the physical throttle range, so both stay in [0, 1].
#include <cmath>
#include "fx/annotate.h"

struct ThrottleShaper {
    double lp FX_RANGE(0.0, 1.0);    // low-pass state
    double out FX_RANGE(0.0, 1.0);   // rate-limited command
};

FX_KERNEL double throttle_shaper(double lever FX_RANGE(0.0, 1.0),
                                 int reset FX_RANGE(0, 1),
                                 ThrottleShaper& s) FX_RANGE(0.0, 1.0)
{
    const double alpha = 0.1;             // tau = dt (1 - alpha) / alpha = 90 ms
    const double max_step = 2.0 * 0.01;   // 2 per second at dt = 0.01 s

    if (reset != 0) {
        s.lp = lever;
        s.out = lever;
    } else {
        s.lp = (1.0 - alpha) * s.lp + alpha * lever;
        double d = s.lp - s.out;
        double step = (d > max_step) ? max_step : ((d < -max_step) ? -max_step : d);
        s.out = fmax(0.0, fmin(1.0, s.out + step));
    }
    return s.out;
}
