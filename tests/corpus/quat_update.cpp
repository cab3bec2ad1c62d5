// Attitude quaternion propagation from body rates, 500 Hz AHRS.
// First-order integration of q_dot = 0.5 * q (x) [0, w], then renormalisation.
// Ranges: gyro full scale is +/-2000 deg/s = +/-34.9 rad/s per axis. The
// components of a unit quaternion lie in [-1, 1] (scalar first: w, x, y, z).
// For a unit input the squared norm after one step is 1 + (|w| dt / 2)^2,
// at most 1.004 at full rate on all axes, so [0.9, 1.1] is a safe assumption.
#include <cmath>
#include "fx/annotate.h"

struct Quat {
    double q[4] FX_RANGE(-1.0, 1.0);
};

struct BodyRates {
    double w[3] FX_RANGE(-34.9, 34.9);   // rad/s, body x y z
};

FX_KERNEL void quat_update(Quat& att, const BodyRates& gyro)
{
    const double dt = 0.002;
    const double half_dt = 0.5 * dt;

    double hx = gyro.w[0] * half_dt;
    double hy = gyro.w[1] * half_dt;
    double hz = gyro.w[2] * half_dt;
    double q0 = att.q[0];
    double q1 = att.q[1];
    double q2 = att.q[2];
    double q3 = att.q[3];

    double n[4];
    n[0] = q0 - hx * q1 - hy * q2 - hz * q3;
    n[1] = q1 + hx * q0 + hz * q2 - hy * q3;
    n[2] = q2 + hy * q0 - hz * q1 + hx * q3;
    n[3] = q3 + hz * q0 + hy * q1 - hx * q2;

    double norm2 = 0.0;
    for (int i = 0; i < 4; ++i) {
        norm2 += n[i] * n[i];
    }
    double inv = 1.0 / sqrt(fx::range(norm2, 0.9, 1.1));
    for (int i = 0; i < 4; ++i) {
        att.q[i] = n[i] * inv;
    }
}

// Added by the fxscale team after the corpus was written: verify draws each component in
// [-1, 1], which is almost never a unit quaternion (most trials broke the fx::range above
// and were rejected); this makes every draw one (FX_DRAW, fx/annotate.h).
FX_DRAW(quat_update) void unit_attitude(Quat& att, BodyRates&)
{
    const double n = std::sqrt(att.q[0] * att.q[0] + att.q[1] * att.q[1] + att.q[2] * att.q[2] +
                               att.q[3] * att.q[3]);
    for (int i = 0; i < 4; ++i)
        att.q[i] /= n;
}
