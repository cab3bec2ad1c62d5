// TRIAD-style frame construction: the unit normal n = (a x b) / |a x b| of
// the plane spanned by two measured unit vectors (sun sensor direction a and
// magnetometer direction b) in a small-satellite attitude determination.
// The same struct type is used for the inputs and for the output.
// Ranges: components of unit vectors lie in [-1, 1]. The caller only runs
// TRIAD when the vectors are at least ~6 deg apart, i.e. |a x b|^2 >= 0.01;
// for unit vectors |a x b|^2 <= 1 (1.01 allows for sensor rounding).
#include <cmath>
#include "fx/annotate.h"

struct Vec3 {
    double x FX_RANGE(-1.0, 1.0);
    double y FX_RANGE(-1.0, 1.0);
    double z FX_RANGE(-1.0, 1.0);
};

static double det2(double a, double b, double c, double d)
{
    return a * d - b * c;
}

FX_KERNEL void triad_normal(const Vec3& a, const Vec3& b, Vec3& n)
{
    double cx = det2(a.y, a.z, b.y, b.z);
    double cy = det2(a.z, a.x, b.z, b.x);
    double cz = det2(a.x, a.y, b.x, b.y);

    double len2 = cx * cx + cy * cy + cz * cz;
    double inv = 1.0 / sqrt(fx::range(len2, 0.01, 1.01));
    n.x = cx * inv;
    n.y = cy * inv;
    n.z = cz * inv;
}
