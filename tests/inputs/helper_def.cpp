// A helper with no kernel of its own, called from a kernel in another file
// (verify/kernel_subset.cpp).
#include "fx/annotate.h"
double scaled_sum(double a, double b) { return 0.5 * a + 0.25 * b; }
FX_KERNEL double other(double x FX_RANGE(-1, 1)) { return scaled_sum(x, x); }
