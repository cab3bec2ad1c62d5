// atan(x) on [-1, 1]: odd minimax polynomial of degree 9 (Abramowitz & Stegun
// 4.4.49, |error| <= 1e-5), Horner form in x^2. Used as the building block of
// a table-free atan2 in the heading computation.
// Ranges: the argument is a ratio already folded into [-1, 1] by the caller;
// the result is atan(x) +/- 1e-5, i.e. within +/-(pi/4 + 1e-5) < 0.7855.
#include "fx/annotate.h"

FX_KERNEL double atan_poly(double x FX_RANGE(-1.0, 1.0)) FX_RANGE(-0.7855, 0.7855)
{
    const double a1 = 0.9998660;
    const double a3 = -0.3302995;
    const double a5 = 0.1801410;
    const double a7 = -0.0851330;
    const double a9 = 0.0208351;

    double x2 = x * x;
    return x * (a1 + x2 * (a3 + x2 * (a5 + x2 * (a7 + x2 * a9))));
}
