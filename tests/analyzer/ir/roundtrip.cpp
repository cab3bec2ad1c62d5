// The textual IR parses back: on the corpus (kernels written outside the project) and the
// frontend's own golden, the located IR printed, parsed and printed again is the same text,
// and the analysis and the emitted code from the IR file are those from the source; the same on
// random programs.
// RUN: python3 %S/../../tools/ir_roundtrip.py %fxscale %fx_include %t %S/../../corpus/*.cpp %S/../frontend/lowering.cpp | FileCheck %s
// CHECK: alpha_beta.cpp: same IR, analysis and code
// CHECK: lowering.cpp: same IR, analysis and code
// CHECK: 28 files: 0 round trips differ
// And on random programs of fxfuzz's generator (code nobody wrote):
// RUN: rm -rf %t.gen && python3 %S/../../tools/fuzz_programs.py %t.gen 7000 20
// RUN: python3 %S/../../tools/ir_roundtrip.py %fxscale %fx_include %t.rand %t.gen/*.cpp | FileCheck %s --check-prefix=RANDOM
// RANDOM: 20 files: 0 round trips differ
