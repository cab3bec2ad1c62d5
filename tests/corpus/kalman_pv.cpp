// 2-state Kalman filter (position, velocity) for an electric linear actuator
// whose position is read from a potentiometer; 100 Hz, scalar measurement.
// Units: mm and mm/s. Ranges: stroke 0..300 mm; the pot reading including noise
// and end-stop overshoot lies in -5..305 mm; the actuator cannot exceed
// 500 mm/s. Covariance: the initial P = diag(100 mm^2, 1e4 (mm/s)^2) is the
// ceiling, |p01| <= sqrt(p00 p11) = 1000, and the diagonal floor of 0.01 is the
// usual guard that keeps P positive definite in limited precision.
#include <cmath>
#include "fx/annotate.h"

struct KfPosVel {
    double pos FX_RANGE(0.0, 300.0);        // mm
    double vel FX_RANGE(-500.0, 500.0);     // mm/s
    double p00 FX_RANGE(0.01, 100.0);       // mm^2
    double p01 FX_RANGE(-1000.0, 1000.0);   // mm^2/s
    double p11 FX_RANGE(0.01, 10000.0);     // mm^2/s^2
};

FX_KERNEL void kalman_pv(double z FX_RANGE(-5.0, 305.0), KfPosVel& s)
{
    const double dt = 0.01;
    const double q00 = 0.01;    // process noise on position, mm^2 per step
    const double q11 = 4.0;     // process noise on velocity, (mm/s)^2 per step
    const double r = 4.0;       // measurement noise, (2 mm)^2

    // predict: x = F x, P = F P F' + Q with F = [1 dt; 0 1]
    double xp = s.pos + dt * s.vel;
    double pp00 = fmax(0.01, s.p00 + dt * (2.0 * s.p01 + dt * s.p11) + q00);
    double pp01 = s.p01 + dt * s.p11;
    double pp11 = s.p11 + q11;

    // update with H = [1 0]
    double S = pp00 + r;
    double k0 = pp00 / S;
    double k1 = pp01 / S;
    double innov = z - xp;
    s.pos = fmax(0.0, fmin(300.0, xp + k0 * innov));
    s.vel = fmax(-500.0, fmin(500.0, s.vel + k1 * innov));
    s.p00 = fmax(0.01, fmin(100.0, (1.0 - k0) * pp00));
    s.p01 = fmax(-1000.0, fmin(1000.0, (1.0 - k0) * pp01));
    s.p11 = fmax(0.01, fmin(10000.0, pp11 - k1 * pp01));
}
