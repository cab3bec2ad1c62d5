// Syntax errors, empty files, binary files and missing files: a clear message, exit 2,
// and no output file written.
// RUN: printf 'FX_KERNEL void k( {\n' > %t.syntax.cpp
// RUN: %exitcode %fxscale analyze %t.syntax.cpp -o %t.out.json --format=json -- 2>&1 | FileCheck %s --check-prefix=SYNTAX
// SYNTAX: error:
// SYNTAX: fxscale: the input does not parse; nothing was analysed
// SYNTAX: exit: 2
// RUN: not test -e %t.out.json
// RUN: printf '' > %t.empty.cpp
// RUN: %exitcode %fxscale analyze %t.empty.cpp -- 2>&1 | FileCheck %s --check-prefix=EMPTY
// EMPTY: fxscale: no FX_KERNEL function in the input; nothing to analyse
// EMPTY: exit: 2
// RUN: printf '\177ELF\001\001\000\000\000\377\376' > %t.binary.cpp
// RUN: %exitcode %fxscale analyze %t.binary.cpp -- 2>&1 | FileCheck %s --check-prefix=BINARY
// BINARY: error:
// BINARY: exit: 2
// RUN: %exitcode %fxscale analyze %t.does-not-exist.cpp -- 2>&1 | FileCheck %s --check-prefix=MISSING
// MISSING: exit: 2
// RUN: %exitcode %fxscale frobnicate %s 2>&1 | FileCheck %s --check-prefix=USAGE
// USAGE: fxscale: unknown command 'frobnicate'
// USAGE: exit: 2
// RUN: %exitcode %fxscale analyze %s --format=xml -- 2>&1 | FileCheck %s --check-prefix=FORMAT
// FORMAT: unknown --format 'xml'
// FORMAT: exit: 2
// A compiler-driver error (an unknown -std) stops the analysis: exit 2, no report written.
// RUN: %exitcode %fxscale analyze %s --format=json -o %t.std.json -- -std=c++99 2>&1 | FileCheck %s --check-prefix=STD
// STD: error: invalid value 'c++99' in '-std=c++99'
// STD: fxscale: the input does not parse; nothing was analysed
// STD: exit: 2
// RUN: not test -e %t.std.json
