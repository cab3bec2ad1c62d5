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
// RUN: %exitcode %fxscale analyze %t.does-not-exist.cpp -- 2>&1 | FileCheck %s --check-prefix=MISSING --implicit-check-not=error:
// MISSING: fxscale: '{{.*}}does-not-exist.cpp': no such file
// MISSING-NEXT: exit: 2
// RUN: rm -rf %t.dir.cpp && mkdir -p %t.dir.cpp && %exitcode %fxscale emit %t.dir.cpp -o %t.dir.out -- 2>&1 | FileCheck %s --check-prefix=DIRIN
// DIRIN: fxscale: '{{.*}}dir.cpp': not a regular file
// DIRIN: exit: 2
// RUN: not test -e %t.dir.out
// An output in a folder that does not exist: the message names the path given.
// RUN: printf '#include "fx/annotate.h"\nFX_KERNEL double h(double x FX_RANGE(-1, 1)) { return 0.5 * x; }\n' > %t.ok.cpp
// RUN: %exitcode %fxscale analyze %t.ok.cpp -o %t.nodir/r.json -- 2>&1 | FileCheck %s --check-prefix=NODIR
// NODIR: fxscale: cannot write '{{.*}}nodir/r.json': No such file or directory
// NODIR: exit: 2
// RUN: %exitcode %fxscale frobnicate %s 2>&1 | FileCheck %s --check-prefix=USAGE
// USAGE: fxscale: unknown command 'frobnicate'
// USAGE: exit: 2
// RUN: %exitcode %fxscale analyze %s --format=xml -- 2>&1 | FileCheck %s --check-prefix=FORMAT
// FORMAT: unknown --format 'xml'
// FORMAT: exit: 2
// An option of another subcommand is an error, not ignored; the usage line is the
// subcommand's own.
// RUN: %exitcode %fxscale analyze %s --trials 5 -- 2>&1 | FileCheck %s --check-prefix=MISPLACED
// MISPLACED: fxscale: --trials does not apply to analyze
// MISPLACED-NEXT: usage: fxscale analyze FILE...
// MISPLACED: exit: 2
// RUN: %exitcode %fxscale emit %s -o %t.never --seed 3 -- 2>&1 | FileCheck %s --check-prefix=MISPLACED-EMIT
// MISPLACED-EMIT: fxscale: --seed does not apply to emit
// MISPLACED-EMIT-NEXT: usage: fxscale emit FILE... -o DIR
// MISPLACED-EMIT: exit: 2
// RUN: not test -e %t.never
// RUN: %exitcode %fxscale verify %s --format=sarif -- 2>&1 | FileCheck %s --check-prefix=VERIFY-USAGE
// VERIFY-USAGE: fxscale: verify reports as text or json
// VERIFY-USAGE-NEXT: usage: fxscale verify FILE...
// RUN: printf 'x\n' > %t.inputs.csv
// RUN: %exitcode %fxscale verify %s --trials 9 --inputs %t.inputs.csv -- 2>&1 | FileCheck %s --check-prefix=BOTH
// BOTH: fxscale: --trials and --inputs: with --inputs the calls are the file's rows
// BOTH: exit: 2
// A range whose bounds are tiny is printed as written, not as 0.000000.
// RUN: printf '#include "fx/annotate.h"\nFX_KERNEL double k(double x FX_RANGE(3e-9, 1e-9)) { return x; }\n' > %t.tiny.cpp
// RUN: %exitcode %fxscale analyze %t.tiny.cpp -- -I%fx_include 2>&1 | FileCheck %s --check-prefix=TINY
// TINY: range lower bound 3e-09 exceeds upper bound 1e-09
// TINY: exit: 2
// A compiler-driver error (an unknown -std) stops the analysis: exit 2, no report written.
// RUN: %exitcode %fxscale analyze %s --format=json -o %t.std.json -- -std=c++99 2>&1 | FileCheck %s --check-prefix=STD
// STD: error: invalid value 'c++99' in '-std=c++99'
// STD: fxscale: the input does not parse; nothing was analysed
// STD: exit: 2
// RUN: not test -e %t.std.json
