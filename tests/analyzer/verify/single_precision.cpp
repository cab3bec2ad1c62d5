// A source in single precision (float): fxscale analyses it as real arithmetic, as it does
// double, and emits the same kind of code; verify compares the compiled original, which
// rounds to 24 bits at every operation, with the IR at that precision (1e-4 of a value's
// magnitude) instead of libm's last bits, so a float kernel verifies clean. Before, every
// float kernel failed: "the original and the IR differ" on nearly all its values.
// RUN: %fxscale verify --trials 300 %s -- | FileCheck %s
// RUN: %fxscale verify --trials 300 --target truncating %s -- | FileCheck %s
// CHECK: | `lowpass` | 300 | 600 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 | 0 / 0 | 0 | same | clean |
// CHECK: verify: clean
// analyze says so, in text and in JSON (double-only kernels: false, report/formats.cpp):
// RUN: %fxscale analyze %s -- 2>&1 | FileCheck %s --check-prefix=NOTE
// NOTE: fxscale: note: the kernels declare float values: fxscale analyses them as exact reals, so the error bounds are of the fixed-point code against exact arithmetic
// RUN: %fxscale analyze --format json %s -- | FileCheck %s --check-prefix=JSON
// JSON: "float_as_real": true,
#include "fx/annotate.h"

struct Filter {
  float y FX_RANGE(-10.0f, 10.0f);
};

FX_KERNEL float lowpass(Filter &f, float x FX_RANGE(-10.0f, 10.0f)) {
  const float a = 0.125f;
  f.y = f.y + a * (x - f.y);
  return f.y * 0.5f + x * 0.25f;
}
