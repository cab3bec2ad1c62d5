// The stage folders include one another one way: no cycle (verify takes an analysis, it
// does not include the driver), and algorithm/ does not use bench/.
// RUN: python3 %S/../tools/include_graph.py %fx_include/.. | FileCheck %s
// CHECK: analyzer/emit -> ir, range, scale
// CHECK: analyzer/verify -> cost, emit, exec, ir, range, scale
// CHECK-NOT: CYCLE
// CHECK-NOT: algorithm uses bench
// CHECK: no cycle
