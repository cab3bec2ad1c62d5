// runtime_nearest_test.cpp: the runtime under round-to-nearest, checked mode.
#define FX_ROUNDING 0
#define FX_CHECKED 1
#include "fx_runtime.h"
#include "runtime_cases.inc"
