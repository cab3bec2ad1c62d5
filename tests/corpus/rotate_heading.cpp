// Dead reckoning of a ground robot, 50 Hz: rotate the body-frame odometry
// velocity into the site frame by the heading psi, then integrate position.
// Ranges: wheel odometry gives |vx|, |vy| <= 5 m/s (vy is lateral slip,
// normally small, same bound kept); psi is the fused heading in [-pi, pi].
// Rotated components are bounded by |v| <= 5 sqrt(2) = 7.071 m/s. The robot
// works on a 1 km x 1 km site centred at the origin; the position estimate is
// clamped at the site fence.
#include <cmath>
#include "fx/annotate.h"

struct BodyVel {
    double vx FX_RANGE(-5.0, 5.0);   // m/s, forward
    double vy FX_RANGE(-5.0, 5.0);   // m/s, left
};

struct SiteVel {
    double vn FX_RANGE(-7.08, 7.08);   // m/s, north
    double ve FX_RANGE(-7.08, 7.08);   // m/s, east
};

struct SitePos {
    double north FX_RANGE(-500.0, 500.0);   // m
    double east FX_RANGE(-500.0, 500.0);    // m
};

FX_KERNEL void dead_reckon(const BodyVel& vb,
                           double psi FX_RANGE(-3.141592653589793, 3.141592653589793),
                           SiteVel& vs, SitePos& pos)
{
    const double dt = 0.02;
    double c = cos(psi);
    double s = sin(psi);

    vs.vn = c * vb.vx - s * vb.vy;
    vs.ve = s * vb.vx + c * vb.vy;

    pos.north = fmax(-500.0, fmin(500.0, pos.north + dt * vs.vn));
    pos.east = fmax(-500.0, fmin(500.0, pos.east + dt * vs.ve));
}
