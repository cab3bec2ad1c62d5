// Lead-lag compensator for a servo position loop, 1 kHz, Tustin discretised:
// C(s) = K (1 + s/10) / (1 + s/100)  *  (s + 1) / (s + 0.1),  K = 2.
// The lead adds phase around sqrt(10 * 100) = 31.6 rad/s (crossover); the lag
// adds 20 dB of stiffness at low frequency.
// Ranges: the trajectory generator keeps the position error within +/-0.5 rad.
// Lead section: L1 norm of its impulse response is 36.29, so from rest its
// output stays within +/-18.14; it is saturated at +/-18.2 (never active then).
// Lag section output is the motor voltage, saturated at the +/-12 V supply;
// storing the saturated value is the anti-windup of the lag's slow pole.
#include <cmath>
#include "fx/annotate.h"

struct LeadLagState {
    double e1 FX_RANGE(-0.5, 0.5);     // e[n-1], rad
    double v1 FX_RANGE(-18.2, 18.2);   // lead output [n-1]
    double u1 FX_RANGE(-12.0, 12.0);   // lag output [n-1], V
};

FX_KERNEL double lead_lag(double e FX_RANGE(-0.5, 0.5), LeadLagState& s) FX_RANGE(-12.0, 12.0)
{
    // lead: K (201 - 199 z^-1) / (21 - 19 z^-1)
    const double lb0 = 19.14285714;
    const double lb1 = -18.95238095;
    const double la1 = -0.90476190;
    // lag: (2001 - 1999 z^-1) / (2000.1 - 1999.9 z^-1)
    const double gb0 = 1.00044998;
    const double gb1 = -0.99945003;
    const double ga1 = -0.99990000;

    double v = fmax(-18.2, fmin(18.2, lb0 * e + lb1 * s.e1 - la1 * s.v1));
    double u = fmax(-12.0, fmin(12.0, gb0 * v + gb1 * s.v1 - ga1 * s.u1));

    s.e1 = e;
    s.v1 = v;
    s.u1 = u;
    return u;
}
