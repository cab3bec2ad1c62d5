// runtime_truncate_test.cpp: the runtime under truncation, checked mode.
#define FX_ROUNDING 1
#define FX_CHECKED 1
#include "fx_runtime.h"
#include "runtime_cases.inc"
