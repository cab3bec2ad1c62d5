// Reduced from random programs (fxfuzz seeds 2002445, 2003444, 2003715, 2005715, 2007170,
// 2007189 of the 10,000-program run): a dictated price that is not a power of two is
// converted by a 32-bit constant m 2^-s (m in [2^29, 2^30]), and the error of m itself was
// counted as half an LSB of the target price. It is a relative error of up to 2^-30, so up to
// two LSB near the top of the word: 473 at 2.5e-7 converted to 2^-22 was off by 1.44 times
// its bound. The bound now counts |x| 2^-30.
// RUN: %exitcode %fxscale verify %s --trials=300 -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

struct In {
  double f FX_RANGE(0.0, 473.4573626502265) FX_PRICE(2.5e-7);
};
struct Out {
  double g FX_RANGE(0.0, 473.4573626502265) FX_PRICE(2.5e-7);
};
FX_KERNEL double pass(const In &in) { return in.f; }
FX_KERNEL void store(Out &out, double x FX_RANGE(0.0, 473.4573626502265)) { out.g = x; }
// CHECK: | `pass` | 300 | 300 | 0 |
// CHECK: | `store` | 300 | 300 | 0 |
// CHECK: verify: clean
// CHECK: exit: 0
