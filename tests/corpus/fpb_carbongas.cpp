// FPBench "carbonGas": van der Waals equation of state for 1000 molecules of
// CO2 at 300 K and 35 MPa, as a function of the volume v (m^3). The k n T term
// (about 4e-18) is negligible next to the rest and is kept on purpose: that
// is what makes the benchmark interesting for range/precision analysis.
// Ranges: benchmark precondition v in [0.1, 0.5]. The expression is increasing
// in v there: 4.30e6 at v = 0.1, 1.674e7 at v = 0.5.
#include "fx/annotate.h"

FX_KERNEL double carbon_gas(double v FX_RANGE(0.1, 0.5)) FX_RANGE(4.0e6, 1.7e7)
{
    const double p = 3.5e7;           // Pa
    const double a = 0.401;           // Pa m^6
    const double b = 42.7e-6;         // m^3
    const double t = 300.0;           // K
    const double n = 1000.0;
    const double k = 1.3806503e-23;   // J/K, Boltzmann constant

    return (p + a * (n / v) * (n / v)) * (v - n * b) - k * n * t;
}
