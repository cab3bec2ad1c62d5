// The textual IR parses back: on the corpus (kernels written outside the project) and the
// frontend's own golden, the located IR printed, parsed and printed again is the same text,
// and the analysis and the emitted code from the IR file are those from the source.
// RUN: python3 %S/../../tools/ir_roundtrip.py %fxscale %fx_include %t %S/../../corpus/*.cpp %S/../frontend/lowering.cpp | FileCheck %s
// CHECK: alpha_beta.cpp: same IR, analysis and code
// CHECK: lowering.cpp: same IR, analysis and code
// CHECK: 28 files: 0 round trips differ
