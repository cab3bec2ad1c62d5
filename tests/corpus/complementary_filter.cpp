// Complementary filter for roll and pitch of a small multirotor, 200 Hz.
// Ranges: gyro +/-250 deg/s = +/-4.36 rad/s; accelerometer +/-4 g = +/-39.2 m/s^2.
// The accelerometer correction is applied only while |a| is within 0.85..1.15 g
// (not manoeuvring); inside that branch |a|^2 lies in [69.4, 127.2] and
// ay^2 + az^2 = |a|^2 cos^2(pitch) is floored at half of 69.4 (pitch <= 45 deg).
// The accel tilt is limited to the +/-45 deg envelope (|sin| <= 0.7071), where
// the 7th-order asin series is good to 0.002 rad. The estimate saturates at
// +/-90 deg.
#include <cmath>
#include "fx/annotate.h"

struct ImuSample {
    double gyro[3] FX_RANGE(-4.36, 4.36);   // rad/s, body p q r
    double acc[3] FX_RANGE(-39.2, 39.2);    // m/s^2, specific force
};

struct Tilt {
    double roll FX_RANGE(-1.5708, 1.5708);  // rad
    double pitch FX_RANGE(-1.5708, 1.5708); // rad
};

static double asin_series(double s)
{
    double s2 = s * s;
    return s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))));
}

FX_KERNEL void complementary_filter(const ImuSample& m, Tilt& t)
{
    const double dt = 0.005;
    const double k = 0.98;            // gyro weight: tau = k dt / (1 - k) = 0.245 s
    const double s_max = 0.7071;
    const double lo2 = 69.4;          // (0.85 g)^2
    const double hi2 = 127.2;         // (1.15 g)^2

    // gyro propagation, small-angle Euler rates (roll from p, pitch from q)
    double roll = t.roll + m.gyro[0] * dt;
    double pitch = t.pitch + m.gyro[1] * dt;

    double a2 = m.acc[0] * m.acc[0] + m.acc[1] * m.acc[1] + m.acc[2] * m.acc[2];
    if (a2 > lo2 && a2 < hi2) {
        double an = sqrt(fx::range(a2, 69.4, 127.2));
        double ayz2 = m.acc[1] * m.acc[1] + m.acc[2] * m.acc[2];
        double ayz = sqrt(fx::range(fmax(ayz2, 34.7), 34.7, 127.2));
        double sp FX_RANGE(-0.7071, 0.7071) = fmax(-s_max, fmin(s_max, -m.acc[0] / an));
        double sr FX_RANGE(-0.7071, 0.7071) = fmax(-s_max, fmin(s_max, m.acc[1] / ayz));
        roll = k * roll + (1.0 - k) * asin_series(sr);
        pitch = k * pitch + (1.0 - k) * asin_series(sp);
    }
    t.roll = fmax(-1.5708, fmin(1.5708, roll));
    t.pitch = fmax(-1.5708, fmin(1.5708, pitch));
}
