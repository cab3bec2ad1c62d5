// The target interface in the emitted headers: every kernel parameter's, struct field's and
// result's price as constants (FX_PRICE_*, FX_EXP_*, Q format and range in the comment),
// with NAME_to_raw / NAME_from_raw at the target's rounding; constants in the code carry
// their physical value. A C caller that knows only the headers calls the kernel.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %fxscale emit %s -o %t/near -- && FileCheck %s --check-prefix=H < %t/near/interface_fx.h
// RUN: FileCheck %s --check-prefix=T < %t/near/fx_types.h
// RUN: FileCheck %s --check-prefix=C < %t/near/interface_fx.c
// H: int32_t gain(int32_t u, const int32_t (*w)[3], int32_t *out, struct Filt *f);
// H: #define FX_PRICE_gain_u 9.3132257461547852e-10 /* gain::u: 2^-30, Q1.30; range [-1, 1] */
// H-NEXT: #define FX_EXP_gain_u (-30)
// H-NEXT: static inline int32_t gain_u_to_raw(double v) { FX_HOST_IN(v, -1, 1); return fx_to_raw(v, FX_PRICE_gain_u, FX_ROUNDING == FX_ROUND_TRUNCATE); }
// H-NEXT: static inline double gain_u_from_raw(int32_t raw) { return fx_from_raw(raw, FX_PRICE_gain_u); }
// H: #define FX_PRICE_gain_w {{.*}} /* gain::w: 2^-28, Q3.28; range [-5, 5] */
// H: #define FX_PRICE_gain_out {{.*}} /* gain::out: 2^-{{[0-9]+}}, Q{{.*}}; range [{{.*}}] */
// H: #define FX_PRICE_gain_return {{.*}} /* gain's result: 2^-{{[0-9]+}}
// T: #define FX_PRICE_Filt_y {{.*}} /* Filt::y: 2^-{{[0-9]+}}, Q{{.*}}; range
// T: static inline int32_t Filt_y_to_raw(double v)
// C: INT32_C({{[0-9]+}}) /* 0.3 */
// The caller, knowing only the headers: physical values in through *_to_raw, out through
// *_from_raw, compared with the same computation in double; and the rounding of to_raw.
// RUN: cc -std=c99 -Wall -Wextra -Werror -pedantic -I%runtime -I%t/near %inputs/interface_caller.c %t/near/interface_fx.c %t/near/fx_types.c %runtime/fx_runtime.c -lm -o %t/caller
// RUN: %t/caller | FileCheck %s --check-prefix=NEAR
// RUN: clang-14 -std=c99 -Weverything -Werror -Wno-declaration-after-statement -I%runtime -I%t/near -c %inputs/interface_caller.c -o %t/caller.o
// NEAR: raw of +0.7 LSB: 1, of -0.7 LSB: -1, of 2.5 LSB: 3
// NEAR: result within 1e-6 of float: yes, out within 1e-6: yes, Filt::y within 1e-6: yes
// RUN: %fxscale emit %s --target truncating -o %t/trunc -- && FileCheck %s --check-prefix=TRUNCH < %t/trunc/fx_types.h
// A runtime built for the other rounding does not link with it (an outsider's case: it
// linked, and the out-of-line functions rounded to nearest under truncating code).
// RUN: not cc -std=c99 -I%runtime -I%t/trunc %inputs/interface_caller.c %t/trunc/interface_fx.c %t/trunc/fx_types.c %runtime/fx_runtime.c -lm -o %t/mixed 2>&1 | FileCheck %s --check-prefix=MIXED
// MIXED: undefined reference to {{.}}fx_runtime_rounds_by_truncation
// RUN: cc -std=c99 -Wall -Wextra -Werror -pedantic -DFX_ROUNDING=FX_ROUND_TRUNCATE -I%runtime -I%t/trunc %inputs/interface_caller.c %t/trunc/interface_fx.c %t/trunc/fx_types.c %runtime/fx_runtime.c -lm -o %t/caller_trunc
// RUN: %t/caller_trunc | FileCheck %s --check-prefix=TRUNC
// TRUNCH: #define FX_ROUNDING FX_ROUND_TRUNCATE
// TRUNC: raw of +0.7 LSB: 0, of -0.7 LSB: -1, of 2.5 LSB: 2
// TRUNC: result within 1e-6 of float: yes, out within 1e-6: yes, Filt::y within 1e-6: yes
#include "fx/annotate.h"

struct Filt {
  double y FX_RANGE(-4, 4);
};

FX_KERNEL double gain(double u FX_RANGE(-1, 1), const double (&w)[3] FX_RANGE(-5, 5), double &out, Filt &f) {
  out = 0.3 * u * w[0] + 0.25 * w[1] - 0.125 * w[2];
  f.y = 0.5 * f.y + 0.5 * u;
  return out + f.y;
}
