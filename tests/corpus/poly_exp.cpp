// exp(x) on [0, 1]: degree-7 Taylor polynomial in Horner form. This is the core
// of a range-reduced exp() (exp(k + r) = e^k * exp(r), k integer) used by an
// RC-discharge model; truncation error < 3e-5 on [0, 1].
// Ranges: the reduced argument is in [0, 1] by construction; the polynomial is
// increasing there, from 1 to 2.718254 (< e), so the result lies in [1, 2.7183].
#include "fx/annotate.h"

FX_KERNEL double exp01(double x FX_RANGE(0.0, 1.0)) FX_RANGE(1.0, 2.7183)
{
    const double c2 = 1.0 / 2.0;
    const double c3 = 1.0 / 6.0;
    const double c4 = 1.0 / 24.0;
    const double c5 = 1.0 / 120.0;
    const double c6 = 1.0 / 720.0;
    const double c7 = 1.0 / 5040.0;

    return 1.0 + x * (1.0 + x * (c2 + x * (c3 + x * (c4 + x * (c5 + x * (c6 + x * c7))))));
}
