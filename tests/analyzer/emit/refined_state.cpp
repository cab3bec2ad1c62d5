// State a kernel both reads and writes is priced for the hull of what the kernels store into
// it, which may be narrower than its annotation, when a kernel initialises it (reset here):
// that assumes the kernels alone set it. The
// header says so at the field, and in a checked build a host value outside the priced range
// (here 5, inside the annotation [-10, 10] but outside [-1, 1]) is counted as a violated
// assumption at the conversion helper, instead of saturating unseen. --no-refine-state prices
// the annotation.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale emit %s -o %t/refined -- && FileCheck %s --check-prefix=H < %t/refined/fx_types.h
// H: #define FX_PRICE_Prev_last {{.*}} /* Prev::last: 2^-30, Q1.30; range [-1, 1] */
// H-NEXT: /* Prev::last is annotated [-10, 10] but priced for [-1, 1], the hull of what the kernels store into it: this assumes the kernels alone set it
// H: static inline int32_t Prev_last_to_raw(double v) { FX_HOST_IN(v, -1, 1);
// RUN: printf '%%s\n' '#include "fx_types.h"' '#include "refined_state_fx.h"' '#include <stdio.h>' '#include <stdlib.h>' \
// RUN:   'int main(int argc, char **argv) {' '  struct Prev p;' '  p.last = Prev_last_to_raw(argc > 1 ? atof(argv[1]) : 0.0);' \
// RUN:   '  (void)rate(&p, rate_x_to_raw(0.0));' \
// RUN:   '  if (fx_assume_count) printf("violated assumptions: %%ld, first at %%s:%%d\n", fx_assume_count, fx_first_assume_file, fx_first_assume_line);' \
// RUN:   '  else printf("violated assumptions: 0\n");' '  return 0;' '}' > %t/host.c
// RUN: cc -std=c99 -Wall -Wextra -Werror -DFX_CHECKED -I%runtime -I%t/refined %t/host.c %t/refined/refined_state_fx.c %t/refined/fx_types.c %runtime/fx_runtime.c -lm -o %t/host
// RUN: %t/host 0.5 | FileCheck %s --check-prefix=INSIDE
// RUN: %t/host 5 | FileCheck %s --check-prefix=OUTSIDE
// INSIDE: violated assumptions: 0
// OUTSIDE: violated assumptions: 1, first at fx_types.h:{{[0-9]+}}
// RUN: %fxscale emit %s --no-refine-state -o %t/annotated -- && FileCheck %s --check-prefix=NOREFINE < %t/annotated/fx_types.h
// NOREFINE: /* Prev::last: 2^-27, Q4.27; range [-10, 10] */
// NOREFINE-NOT: is annotated
#include "fx/annotate.h"

struct Prev {
  double last FX_RANGE(-10.0, 10.0);
};

FX_KERNEL void reset(Prev &p) { p.last = 0.0; }

FX_KERNEL double rate(Prev &p, double x FX_RANGE(-1.0, 1.0)) {
  const double d = (x - p.last) * 50.0;
  p.last = x;
  return d;
}
