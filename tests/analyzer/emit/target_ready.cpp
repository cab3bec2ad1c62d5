// The emitted code is target-ready: local `const double` coefficients (folded into their
// uses) are not left as set-but-unused locals, so gcc -Wall -Wextra -Werror -pedantic and
// clang -Weverything accept it; the README's build line compiles it; emit refuses a word
// size other than the target's instead of picking 16-bit prices for int32_t fields.
// RUN: rm -rf %t && %fxscale emit %s -o %t --
// RUN: gcc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -I%t -c %t/target_ready_fx.c -o %t/a.o
// RUN: clang-14 -std=c99 -Weverything -Werror -Wno-declaration-after-statement -I%runtime -I%t -c %t/target_ready_fx.c -o %t/b.o
// RUN: cd %t && gcc -std=c99 -I%runtime -I%t -c %t/*_fx.c %t/fx_types.c %runtime/fx_runtime.c
// RUN: FileCheck %s --input-file=%t/target_ready_fx.c
// RUN: %exitcode %fxscale verify %s --trials=300 -- | FileCheck %s --check-prefix=VERIFY
// RUN: %exitcode %fxscale emit %s -o %t.16 --word-bits=16 -- 2>&1 | FileCheck %s --check-prefix=WORD
#include "fx/annotate.h"
#include <cmath>

struct Biquad {
  double z1 FX_RANGE(-4, 4);
  double z2 FX_RANGE(-4, 4);
};

FX_KERNEL double biquad(Biquad &s, double x FX_RANGE(-1, 1)) {
  const double b0 = 0.2, b1 = 0.4, b2 = 0.2, a1 = -0.3, a2 = 0.1;
  double y = b0 * x + s.z1;
  s.z1 = fmin(fmax(b1 * x - a1 * y + s.z2, -4.0), 4.0);
  s.z2 = fmin(fmax(b2 * x - a2 * y, -4.0), 4.0);
  return y;
}
// CHECK: /* b0: folded into its uses */
// CHECK-NOT: int32_t b0;
// VERIFY: verify: clean
// WORD: --word-bits=16: emit writes code for the target's words (32 bits); --word-bits applies to analyze only
// WORD: exit: 2
