// fxscale emit: C99 that compiles warning-free (gcc -std=c99 -Wall -Wextra -Werror
// -pedantic; clang -Weverything apart from the C90 declaration-after-statement warning),
// runs, is byte-identical on a second run, and carries the price sheet.
// RUN: rm -rf %t.dir %t.again
// RUN: %fxscale emit %s -o %t.dir -- | FileCheck %s --check-prefix=WROTE
// WROTE: fxscale: wrote 7 files to
// RUN: %fxscale emit %s -o %t.again --
// RUN: diff -r %t.dir %t.again
// RUN: gcc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -c %t.dir/emit_fx.c -o %t.o
// RUN: gcc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -c %t.dir/fx_types.c -o %t.types.o
// RUN: clang-14 -std=c99 -Weverything -Werror -Wno-declaration-after-statement -I%runtime -c %t.dir/emit_fx.c -o %t.clang.o
// RUN: gcc -std=c99 -Wall -Wextra -Werror -I%runtime -I%t.dir %S/emit_main.c %t.o %t.types.o %runtime/fx_runtime.c -lm -o %t.exe
// RUN: %t.exe | FileCheck %s --check-prefix=EXEC
// RUN: FileCheck %s --check-prefix=C < %t.dir/emit_fx.c
// RUN: FileCheck %s --check-prefix=SHEET < %t.dir/prices.md
// RUN: FileCheck %s --check-prefix=CSV < %t.dir/prices.csv
#include "fx/annotate.h"
#include <cmath>

struct Acc {
  double sum FX_RANGE(-8.0, 8.0);
  double w[3] FX_RANGE(-1.0, 1.0);
};

FX_KERNEL double step(Acc &a, double x FX_RANGE(-1.0, 1.0)) {
  for (int i = 0; i < 3; ++i)
    a.w[i] = 0.5 * a.w[i] + 0.25 * x;
  a.sum = fmin(fmax(a.sum + a.w[0] * x, -8.0), 8.0);
  return a.sum / 8.0;
}
// C: /* emit.cpp:[[@LINE-6]] */
// C: int32_t step(struct Acc *a, int32_t x)
// C: /* emit.cpp:{{[0-9]+}} */ for (int32_t i = 0; i < 3; i += 1) {
// C: fx_mul(
// EXEC-LABEL: fixed point:
// EXEC: step 100: {{-?[0-9]+\.[0-9]+}} (float {{-?[0-9]+\.[0-9]+}}), difference below 1e-6: yes
// SHEET: | `Acc::sum` | [-8, 8] | 2^-27 | [-1073741824, 1073741824] |
// CSV: value,lo,hi,price,raw_lo,raw_hi,headroom_bits,error
// CSV: Acc::w[0],-1,1,9.3132257461547852e-10,
