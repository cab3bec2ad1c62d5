// float_original.cpp: lowpass.cpp compiled as the float reference, in its own namespace so
// that main.cpp can hold it beside the emitted C function of the same name.
#include "fx/annotate.h"

namespace flt {
#include "lowpass.cpp"
}
