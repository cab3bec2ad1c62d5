// Reduced from a random program (fxfuzz seed 2000731): t - t has the exact range [0, 0],
// so its price can be far finer than t's (2^-83 against 2^-31 here), and the emitted fx_sub_at brought both
// operands to that price before subtracting: a 52-bit left shift of a 31-bit value, two
// overflows per call in the checked build, although the difference fits. The runtime now
// subtracts at the finer operand's price and then brings the (exact) difference to 2^e.
// RUN: %exitcode %fxscale verify %s --trials=200 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"
#include <cmath>

struct State {
  double s FX_RANGE(-0.0015673990085219847, 0.0015673990085219847);
};

// The stores make the state's refined range the point 0.0015674, so t is the point 0.9984
// (price 2^-31) and t - t is priced at 2^-83.
FX_KERNEL double k(State &st, double x FX_RANGE(0.0, 84.0)) {
  double t = 1.0 - st.s;
  double r = fmin(t - t, 0.1 + x) + x * 3.0;
  st.s = fmin(fmax(9.0 + st.s, -0.0015673990085219847), 0.0015673990085219847);
  return r;
}
// CHECK: | kernel | trials | values compared | above bound | largest diff / bound | largest diff (LSB) | largest fixed − float | outside static range | overflows |
// CHECK: | `k` | 200 | 400 | 0 | {{[^|]+}} | {{[^|]+}} | {{[^|]+}} | 0 | 0 |
// CHECK: verify: clean
// CHECK: exit: 0
