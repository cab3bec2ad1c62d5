// Every analyzer golden that analyses without error-level findings is emitted, the C it
// gets compiles warning-free under gcc -std=c99 -Wall -Wextra -Werror -pedantic and clang
// -Weverything (apart from -Wdeclaration-after-statement, a C90 compatibility warning), and
// `fxscale verify` runs it against its float original, under round-to-nearest and under
// truncation (the two targets): every result and state value within
// its static error bound and range, no overflow, no fx::range violated.
// RUN: rm -rf %t.dir && mkdir -p %t.dir
// RUN: python3 %S/../../tools/emit_goldens.py %fxscale %runtime %t.dir %S/../range/*.cpp %S/../scale/*.cpp %S/../check/*.cpp %S/../report/*.cpp | FileCheck %s
// CHECK-DAG: affine: emitted, compiles: yes, verify: clean
// CHECK-DAG: loops: emitted, compiles: yes, verify: clean
// CHECK-DAG: struct_roles: emitted, compiles: yes, verify: clean
// CHECK-DAG: z3: emitted, compiles: yes, verify: clean
// CHECK-DAG: prices: emitted, compiles: yes, verify: clean
// CHECK-DAG: fixed_values: emitted, compiles: yes, verify: clean
// CHECK-DAG: additions: emitted, compiles: yes, verify: clean
// CHECK-DAG: dynamic_range: emitted, compiles: yes, verify: clean
// assume.cpp states fx::range(a - b, -0.1, 0.1) for a, b in [-1, 1] on purpose (the
// unproven-assumption golden): verify rejects the random inputs that break it and the code
// is clean on the rest.
// CHECK-DAG: assume: emitted, compiles: yes, verify: clean
// CHECK-DAG: domain: refused (error-level findings)
// state.cpp's and formats.cpp's unsaturated integrators leave their annotations from states
// and inputs inside them (fx-refuted-range names which).
// CHECK-DAG: state: refused (error-level findings)
// CHECK-DAG: formats: refused (error-level findings)
// CHECK-DAG: dictated_overflow: refused (error-level findings)
// CHECK-NOT: compiles: NO
