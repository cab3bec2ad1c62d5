// Every analyzer golden that analyses without error-level findings is emitted, and the C it
// gets compiles warning-free under gcc -std=c99 -Wall -Wextra -Werror -pedantic and clang
// -Weverything (apart from -Wdeclaration-after-statement, a C90 compatibility warning).
// RUN: rm -rf %t.dir && mkdir -p %t.dir
// RUN: python3 %S/../../tools/emit_goldens.py %fxscale %runtime %t.dir %S/../range/*.cpp %S/../scale/*.cpp %S/../check/*.cpp %S/../report/*.cpp | FileCheck %s
// CHECK-DAG: affine: emitted, compiles: yes
// CHECK-DAG: loops: emitted, compiles: yes
// CHECK-DAG: state: emitted, compiles: yes
// CHECK-DAG: z3: emitted, compiles: yes
// CHECK-DAG: assume: emitted, compiles: yes
// CHECK-DAG: prices: emitted, compiles: yes
// CHECK-DAG: additions: emitted, compiles: yes
// CHECK-DAG: dynamic_range: emitted, compiles: yes
// CHECK-DAG: formats: emitted, compiles: yes
// CHECK-DAG: domain: refused (error-level findings)
// CHECK-DAG: dictated_overflow: refused (error-level findings)
// CHECK-NOT: compiles: NO
