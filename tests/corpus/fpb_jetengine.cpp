// FPBench "jetEngine": the jet engine control expression from the Rosa set,
// written with the shared subterms t, t2, d, s, s2 of the FPBench version.
// Ranges are the benchmark's preconditions: x1 in [-5, 5], x2 in [-20, 5].
// d = x1^2 + 1 >= 1, so both divisions are safe. The return value is not
// annotated: its range is left to the tool.
#include "fx/annotate.h"

FX_KERNEL double jet_engine(double x1 FX_RANGE(-5.0, 5.0), double x2 FX_RANGE(-20.0, 5.0))
{
    double t = 3.0 * x1 * x1 + 2.0 * x2 - x1;
    double t2 = 3.0 * x1 * x1 - 2.0 * x2 - x1;
    double d = x1 * x1 + 1.0;
    double s = t / d;
    double s2 = t2 / d;
    return x1 + (((2.0 * x1 * s * (s - 3.0) + x1 * x1 * (4.0 * s - 6.0)) * d
                  + 3.0 * x1 * x1 * s + x1 * x1 * x1 + x1) + 3.0 * s2);
}
