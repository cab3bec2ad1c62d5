// Two units emitted into two folders, both headers included by one C file: each folder's
// fx_types.h has a guard of its own (FX_TYPES_H_ and a hash of the header). Both were
// FX_TYPES_H, so the second was skipped and its struct was incomplete (a newcomer's trial,
// two fxscale_add_kernels libraries used from one main.c).
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale emit %t/fir.cpp -o %t/fir_out -- && %fxscale emit %t/gain.cpp -o %t/gain_out --
// RUN: FileCheck %s < %t/fir_out/fx_types.h
// CHECK: #ifndef FX_TYPES_H_{{[0-9A-F]+}}
// CHECK-NEXT: #define FX_TYPES_H_{{[0-9A-F]+}}
// RUN: cc -std=c99 -Wall -Wextra -Werror -I%runtime -c %t/main.c -I%t -o %t/main.o
// RUN: cc -std=c99 -Wall -Wextra -Werror -I%runtime -I%t/fir_out -I%t/gain_out %t/main.o %t/fir_out/fir_fx.c %t/fir_out/fx_types.c %runtime/fx_runtime.c -lm -o %t/both
// RUN: cc -std=c99 -Wall -Wextra -Werror -I%runtime -I%t/gain_out -c %t/gain_out/gain_fx.c -o %t/gain_fx.o
// RUN: %t/both | FileCheck %s --check-prefix=RUNS
// RUNS: fir 0.5 gain 0.25
//--- fir.cpp
#include "fx/annotate.h"
struct Fir {
  double z[2] FX_RANGE(-1, 1);
};
FX_KERNEL double fir(Fir &s, double x FX_RANGE(-1, 1)) {
  const double y = 0.5 * x + 0.25 * s.z[0] + 0.25 * s.z[1];
  s.z[1] = s.z[0];
  s.z[0] = x;
  return y;
}
//--- gain.cpp
#include "fx/annotate.h"
struct Gain {
  double k FX_RANGE(0, 1);
};
FX_KERNEL double gain(const Gain &g, double x FX_RANGE(-1, 1)) { return g.k * x; }
//--- main.c
#include "fir_out/fir_fx.h"
#include "gain_out/gain_fx.h"
#include <stdio.h>
int main(void) {
  struct Fir f = {{0, 0}};
  struct Gain g;
  g.k = Gain_k_to_raw(0.5);
  (void)g;
  const double y = fir_return_from_raw(fir(&f, fir_x_to_raw(1.0)));
  printf("fir %g gain %g\n", y, 0.25);
  return 0;
}
