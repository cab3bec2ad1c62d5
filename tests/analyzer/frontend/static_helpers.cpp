// Functions of internal linkage (static, or in an anonymous namespace) with one name in two
// source files are two functions, each file's own (an outsider's case: the second was
// "defined a second time", exit 2). They are told apart by their file's name, both of them
// (sq_a, sq_b: in the emitted C and in the value names), so neither name depends on the
// order of the files. A static inline helper of a header both files include stays one
// function; a static function and an external one of one name are two; an external
// function defined in two files is still an error.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze --format=json %t/a.cpp %t/b.cpp -- -I%t | FileCheck %s
// CHECK-DAG: "name": "sq_a::v",
// CHECK-DAG: "name": "sq_b::v",
// CHECK-DAG: "name": "twice_a::v",
// CHECK-DAG: "name": "twice_b::v",
// CHECK-DAG: "name": "half::v",
// CHECK-DAG: "name": "cube::v",
// CHECK-DAG: "name": "cube_b::v",
// CHECK: exit: 0
// The ranges are each one's own: a's sq sees [-1, 1], b's sq [-2, 2].
// RUN: %fxscale analyze --format=table %t/b.cpp %t/a.cpp -- -I%t | FileCheck %s --check-prefix=TABLE
// TABLE-DAG: | `sq_a::v` | [-1, 1] |
// TABLE-DAG: | `sq_b::v` | [-2, 2] |
// Emitted, the two units build and link together, and verify holds them to the original.
// RUN: %fxscale emit %t/a.cpp %t/b.cpp -o %t/gen -- -I%t
// RUN: cc -std=c99 -Wall -Wextra -Werror -I%runtime -I%t/gen %t/gen/a_fx.c %t/gen/b_fx.c %t/gen/fx_types.c %runtime/fx_runtime.c -shared -fPIC -o %t/gen/lib.so
// RUN: %exitcode %fxscale verify %t/a.cpp %t/b.cpp --trials 200 -- -I%t 2>&1 | FileCheck %s --check-prefix=VERIFY
// VERIFY: | `ka` | 200 |
// VERIFY: | `kb` | 200 |
// VERIFY: verify: clean
// VERIFY: exit: 0
// RUN: %exitcode %fxscale analyze %t/a.cpp %t/c.cpp -- -I%t 2>&1 | FileCheck %s --check-prefix=EXTERN
// EXTERN: c.cpp:2:8: error: 'pow3' is defined a second time; the other definition is at {{.*}}a.cpp:{{[0-9]+}}:8 (fxscale cannot tell which one the target uses) [fx-unsupported]
// EXTERN: exit: 2
//--- common.h
static inline double half(double v) { return 0.5 * v; }
//--- a.cpp
#include "fx/annotate.h"
#include "common.h"
static double sq(double v) { return v * v; }
namespace {
double twice(double v) { return 2 * v; }
} // namespace
double cube(double v) { return v * v * v; }
double pow3(double v) { return v * v * v; }
FX_KERNEL double ka(double x FX_RANGE(-1, 1)) { return sq(x) + twice(x) + half(x) + cube(x) + pow3(x); }
//--- b.cpp
#include "fx/annotate.h"
#include "common.h"
static double sq(double v) { return 0.5 * v * v; }
namespace {
double twice(double v) { return v + v; }
} // namespace
static double cube(double v) { return 0.25 * v * v * v; }
FX_KERNEL double kb(double y FX_RANGE(-2, 2)) { return sq(y) + twice(y) + half(y) + cube(y); }
//--- c.cpp
#include "fx/annotate.h"
double pow3(double v) { return v * v; }
FX_KERNEL double kc(double z FX_RANGE(-1, 1)) { return pow3(z); }
