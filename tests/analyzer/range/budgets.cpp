// What the analysis cannot finish in seconds is an input error at its line, not a hang or
// a crash: loops of 10^6 x 10^6 (every loop is unrolled) and a 2,000-deep call chain.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s --check-prefix=LOOPS
// RUN: python3 -c "print('#include \"fx/annotate.h\"\ndouble c0(double x) { return x; }'); [print('double c%%d(double x) { return c%%d(x); }' %% (i, i - 1)) for i in range(1, 2001)]; print('FX_KERNEL double top(double x FX_RANGE(-1, 1)) { return c2000(x); }')" > %t.chain.cpp
// RUN: %exitcode %fxscale analyze %t.chain.cpp -- 2>&1 | FileCheck %s --check-prefix=CHAIN
// RUN: %exitcode %fxscale verify %t.chain.cpp -- 2>&1 | FileCheck %s --check-prefix=CHAIN
#include "fx/annotate.h"

FX_KERNEL double n(double x FX_RANGE(-1, 1)) {
  double s = 0;
  for (int i = 0; i < 1000000; ++i)
    for (int j = 0; j < 1000000; ++j)
      s = 0.5 * s + x;
  return s;
}
// LOOPS: budgets.cpp:[[@LINE-4]]:5: error: this loop unrolls beyond 3000000 operations of analysis (fxscale unrolls every loop; 1000000 trips here); loops this long are outside the subset fxscale supports [fx-unsupported]
// LOOPS: exit: 2
// CHAIN: error: calls nested deeper than 64 levels (here 'c1937') are outside the subset fxscale supports [fx-unsupported]
// CHAIN: exit: 2
