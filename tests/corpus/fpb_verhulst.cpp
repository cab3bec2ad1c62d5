// FPBench "verhulst": one step of the Verhulst (logistic) population model,
// r x / (1 + x / K) with growth rate r = 4 and capacity K = 1.11.
// Ranges: benchmark precondition x in [0.1, 0.3]. The map is increasing in x:
// 0.3669 at x = 0.1, 0.9447 at x = 0.3.
#include "fx/annotate.h"

FX_KERNEL double verhulst(double x FX_RANGE(0.1, 0.3)) FX_RANGE(0.36, 0.95)
{
    const double r = 4.0;
    const double K = 1.11;
    return (r * x) / (1.0 + (x / K));
}
