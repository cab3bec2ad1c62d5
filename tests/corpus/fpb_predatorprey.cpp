// FPBench "predatorPrey": predation term of a predator-prey model,
// r x^2 / (1 + (x / K)^2) with r = 4 and K = 1.11.
// Ranges: benchmark precondition x in [0.1, 0.3]. The term is increasing for
// x < K: 0.03968 at x = 0.1, 0.3355 at x = 0.3.
#include "fx/annotate.h"

FX_KERNEL double predator_prey(double x FX_RANGE(0.1, 0.3)) FX_RANGE(0.039, 0.336)
{
    const double r = 4.0;
    const double K = 1.11;
    return (r * x * x) / (1.0 + (x / K) * (x / K));
}
