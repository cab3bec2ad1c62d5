// FPBench "sqroot": degree-4 Taylor polynomial of sqrt(1 + x) around 0.
// Ranges: benchmark precondition x in [0, 1]. The derivative
// 0.5 - 0.25 x + 0.1875 x^2 - 0.15625 x^3 is positive on [0, 1], so the
// result runs from 1 to 1.3984375.
#include "fx/annotate.h"

FX_KERNEL double sqroot_series(double x FX_RANGE(0.0, 1.0)) FX_RANGE(1.0, 1.4)
{
    return 1.0 + 0.5 * x - 0.125 * x * x + 0.0625 * x * x * x
               - 0.0390625 * x * x * x * x;
}
