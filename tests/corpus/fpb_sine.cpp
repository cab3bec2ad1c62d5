// FPBench "sine": degree-7 Taylor polynomial of sin(x), written exactly as
// in the benchmark (explicit powers, no Horner form).
// Ranges: benchmark precondition x in [-1.57079632679, 1.57079632679]. The
// next term is positive and the terms decrease, so 0 <= p(x) <= sin(x) <= 1 on
// [0, pi/2]; p is odd, hence p(x) in [-1, 1].
#include "fx/annotate.h"

FX_KERNEL double sine_taylor(double x FX_RANGE(-1.57079632679, 1.57079632679))
    FX_RANGE(-1.0, 1.0)
{
    return x - (x * x * x) / 6.0 + (x * x * x * x * x) / 120.0
             - (x * x * x * x * x * x * x) / 5040.0;
}
