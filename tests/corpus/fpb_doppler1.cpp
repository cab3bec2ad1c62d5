// FPBench "doppler1" (Darulova & Kuncak, POPL'14): frequency shift of a sound
// source, with the speed of sound t1 = 331.4 + 0.6 T (m/s, T in deg C).
// Ranges are the benchmark's preconditions: u (source speed) in [-100, 100]
// m/s, v (emitted frequency) in [20, 20000] Hz, T in [-30, 50] C. Then
// t1 + u >= 213.4 > 0, and the result lies in [-137.7, -0.0339].
#include "fx/annotate.h"

FX_KERNEL double doppler1(double u FX_RANGE(-100.0, 100.0),
                          double v FX_RANGE(20.0, 20000.0),
                          double T FX_RANGE(-30.0, 50.0)) FX_RANGE(-138.0, -0.03)
{
    double t1 = 331.4 + 0.6 * T;
    return (-t1 * v) / ((t1 + u) * (t1 + u));
}
