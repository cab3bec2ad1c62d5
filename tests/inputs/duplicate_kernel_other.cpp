// The kernel of ../analyzer/frontend/duplicate_kernel.cpp, defined again with another range.
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-100, 100)) { return x * 0.5; }
