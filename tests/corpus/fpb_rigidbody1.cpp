// FPBench "rigidBody1": one component of a rigid-body dynamics expression
// (Rosa / FPTaylor benchmark set).
// Ranges are the benchmark's preconditions: x1, x2, x3 in [-15, 15].
// The result is bounded by 225 + 450 + 15 + 15 = 705, attained at
// (-15, 15, -15) and (15, 15, 15) with opposite signs.
#include "fx/annotate.h"

FX_KERNEL double rigid_body1(double x1 FX_RANGE(-15.0, 15.0),
                             double x2 FX_RANGE(-15.0, 15.0),
                             double x3 FX_RANGE(-15.0, 15.0)) FX_RANGE(-705.0, 705.0)
{
    return -x1 * x2 - 2.0 * x2 * x3 - x1 - x3;
}
