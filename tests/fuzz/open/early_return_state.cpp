#include <cmath>
#include "fx/annotate.h"

struct St { double a[4] FX_RANGE(-16.0, 16.0); double n FX_RANGE(0.0, 8.0); };
struct In { double v[6] FX_RANGE(-1.0, 1.0); };

// a[1] accumulated across the loop, early return from inside it.
FX_KERNEL void early_return(St& s, const In& in)
{
    s.n = 0.0;
    for (int i = 0; i < 6; ++i) {
        s.a[1] = fx::range(s.a[1] * 0.5 + in.v[i], -16.0, 16.0);
        s.n = s.n + 1.0;
        if (in.v[i] > 0.5) {
            return;
        }
    }
    s.a[2] = s.a[1] * 0.5;
}
