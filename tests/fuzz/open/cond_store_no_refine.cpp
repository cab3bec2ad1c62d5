#include "fx/annotate.h"

struct St { double a FX_RANGE(-16.0, 16.0); double b FX_RANGE(-16.0, 16.0); };
struct In { double v[2] FX_RANGE(-1.0, 1.0); };

// control: b written only under an if, no return
FX_KERNEL void cond_store(St& s, const In& in)
{
    if (in.v[0] > 0.5) s.b = in.v[1] * 0.5;
}
