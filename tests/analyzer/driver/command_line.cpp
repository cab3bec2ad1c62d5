// The driver's command line (analyzer/driver/main.cpp): a usage error names what is wrong
// and exits 2 before any work; an IR file stands alone; verify needs the C++ original; the
// located IR is the form an IR file has.
// RUN: rm -rf %t && mkdir -p %t
// RUN: %exitcode %fxscale 2>&1 | FileCheck %s --check-prefix=NONE
// RUN: %exitcode %fxscale frobnicate %s -- 2>&1 | FileCheck %s --check-prefix=UNKNOWN
// RUN: %exitcode %fxscale analyze --format=xml %s -- 2>&1 | FileCheck %s --check-prefix=FORMAT
// RUN: %exitcode %fxscale analyze --dump-ir=fancy %s -- 2>&1 | FileCheck %s --check-prefix=DUMP
// RUN: %exitcode %fxscale emit %s -- 2>&1 | FileCheck %s --check-prefix=EMIT-O
// RUN: %fxscale analyze --dump-ir=located %s -- > %t/k.fxir
// RUN: %exitcode %fxscale analyze %t/k.fxir %s -- 2>&1 | FileCheck %s --check-prefix=ALONE
// RUN: %exitcode %fxscale verify %t/k.fxir -- 2>&1 | FileCheck %s --check-prefix=VERIFY-IR
// RUN: %exitcode %fxscale analyze %t/k.fxir --format=table -- 2>&1 | FileCheck %s --check-prefix=IR
// RUN: %exitcode %fxscale analyze %t/missing.fxir -- 2>&1 | FileCheck %s --check-prefix=MISSING
#include "fx/annotate.h"

FX_KERNEL double scale(double x FX_RANGE(-2.0, 2.0)) { return x * 0.75 + 0.125; }

// NONE: usage: fxscale analyze FILE...
// NONE: exit: 2
// UNKNOWN: unknown command 'frobnicate'
// UNKNOWN: exit: 2
// FORMAT: unknown --format 'xml' (text, json, sarif, table)
// FORMAT: exit: 2
// DUMP: --dump-ir=fancy: the only form is 'located'
// DUMP: exit: 2
// EMIT-O: emit needs -o DIR
// EMIT-O: exit: 2
// ALONE: an IR file (.fxir) is analysed alone, not with other files
// ALONE: exit: 2
// VERIFY-IR: verify runs the compiled C++ original beside the emitted code: give the sources, not an IR file
// VERIFY-IR: exit: 2
// IR: | `scale::return` | [-1.375, 1.625] | proven |
// IR: exit: 0
// MISSING: fxscale: '{{.*}}missing.fxir': no such file
// MISSING: exit: 2
