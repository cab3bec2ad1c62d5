// FPBench "turbine1": first of the three turbine expressions (Rosa set).
// Ranges are the benchmark's preconditions: v in [-4.5, -0.3], w in [0.4, 0.9],
// r in [3.8, 7.8]; so 1 - v >= 1.3 and r^2 >= 14.44. With
// (3 - 2v)/(1 - v) = 2 + 1/(1 - v) in [2.18, 2.77] the result lies in
// [-18.53, -1.99] (max at r = 3.8, w = 0.4, v = -4.5; min at r = 7.8,
// w = 0.9, v = -0.3).
#include "fx/annotate.h"

FX_KERNEL double turbine1(double v FX_RANGE(-4.5, -0.3),
                          double w FX_RANGE(0.4, 0.9),
                          double r FX_RANGE(3.8, 7.8)) FX_RANGE(-18.6, -1.9)
{
    return 3.0 + 2.0 / (r * r) - 0.125 * (3.0 - 2.0 * v) * (w * w * r * r) / (1.0 - v) - 4.5;
}
