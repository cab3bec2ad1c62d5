// emit -o DIR writes only inside DIR, never through a symbolic link, and replaces only
// files fxscale wrote there (its manifest); anything else is exit 2 and stays untouched.
// RUN: rm -rf %t && mkdir -p %t && cp %s %t/k.cpp && cp %s %t/k.orig
// The input file itself, and any other existing file, as DIR:
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/k.cpp -- 2>&1 | FileCheck %s --check-prefix=FILE
// RUN: cmp %t/k.cpp %t/k.orig
// FILE: '{{.*}}k.cpp' exists and is not a directory; emit -o names a directory (nothing was written)
// FILE: exit: 2
// A symbolic link to a directory: refused, the directory's contents untouched.
// RUN: mkdir -p %t/real && echo keep > %t/real/mine.txt && echo mine > %t/real/fx_types.h && ln -s real %t/link
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/link -- 2>&1 | FileCheck %s --check-prefix=LINK
// RUN: grep -qx keep %t/real/mine.txt && grep -qx mine %t/real/fx_types.h
// LINK: '{{.*}}link' is a symbolic link; fxscale writes only into a real directory (nothing was written)
// LINK: exit: 2
// A directory holding a file of an emitted name that fxscale did not write: refused.
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/real -- 2>&1 | FileCheck %s --check-prefix=FOREIGN
// RUN: grep -qx mine %t/real/fx_types.h && not test -e %t/real/k_fx.c
// FOREIGN: '{{.*}}real/fx_types.h' is not written by fxscale
// FOREIGN: nothing was written
// FOREIGN: exit: 2
// Unrelated files in DIR are kept; a second emit replaces fxscale's own files.
// RUN: mkdir -p %t/gen && echo notes > %t/gen/notes.txt
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/gen -- | FileCheck %s --check-prefix=OK
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/gen -- | FileCheck %s --check-prefix=OK
// RUN: grep -qx notes %t/gen/notes.txt && test -f %t/gen/k_fx.c && test -f %t/gen/.fxscale-manifest
// OK: fxscale: wrote {{[0-9]+}} files to
// OK: exit: 0
// A generated file edited by hand is not replaced (nor anything else).
// RUN: echo "/* edited */" >> %t/gen/k_fx.c && cp %t/gen/k_fx.c %t/edited.c && cp %t/gen/k_fx.h %t/k_fx.h.before
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/gen -- 2>&1 | FileCheck %s --check-prefix=EDITED
// RUN: cmp %t/gen/k_fx.c %t/edited.c && cmp %t/gen/k_fx.h %t/k_fx.h.before
// EDITED: '{{.*}}gen/k_fx.c' is changed since fxscale wrote it
// EDITED: exit: 2
// A symbolic link in place of a generated file: refused, its target untouched.
// RUN: mkdir -p %t/gen2 && %fxscale emit %t/k.cpp -o %t/gen2 -- && rm %t/gen2/k_fx.h && ln -s ../k.orig %t/gen2/k_fx.h
// RUN: %exitcode %fxscale emit %t/k.cpp -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=INLINK
// RUN: cmp %t/k.orig %s
// INLINK: '{{.*}}gen2/k_fx.h' is a symbolic link
// INLINK: exit: 2
// analyze -o: never the input file, never a directory.
// RUN: %exitcode %fxscale analyze %t/k.cpp --format=json -o %t/k.cpp -- 2>&1 | FileCheck %s --check-prefix=AINPUT
// RUN: cmp %t/k.cpp %t/k.orig
// AINPUT: is an input file; fxscale does not overwrite its inputs
// AINPUT: exit: 2
// Nor a header the source includes (it was replaced by the JSON), nor any existing source or
// header file, read or not: a report never replaces code.
// RUN: mkdir -p %t/inc && printf '#define KGAIN 0.5\n' > %t/inc/consts.h && cp %t/inc/consts.h %t/consts.orig
// RUN: printf '#include "fx/annotate.h"\n#include "inc/consts.h"\nFX_KERNEL double kk(double x FX_RANGE(-1, 1)) { return KGAIN * x; }\n' > %t/uses.cpp
// RUN: cd %t && %exitcode %fxscale analyze uses.cpp --format=json -o inc/consts.h -- 2>&1 | FileCheck %s --check-prefix=AHEADER
// RUN: cmp %t/inc/consts.h %t/consts.orig
// AHEADER: 'inc/consts.h' is an input file; fxscale does not overwrite its inputs
// AHEADER: exit: 2
// RUN: cp %t/consts.orig %t/other.h && %exitcode %fxscale analyze %t/uses.cpp --format=json -o %t/other.h -- 2>&1 | FileCheck %s --check-prefix=ACODE
// RUN: cmp %t/other.h %t/consts.orig
// ACODE: other.h' is an existing .h file; a report never replaces code: pick another -o
// ACODE: exit: 2
// A report is replaced by the next run's.
// RUN: %fxscale analyze %t/uses.cpp --format=json -o %t/uses.json -- && %fxscale analyze %t/uses.cpp --format=json -o %t/uses.json -- && grep -q '"tool": "fxscale"' %t/uses.json
// A second unit emitted into the same DIR replaces the first one's files: each removal is named.
// RUN: mkdir -p %t/gen3 && echo notes > %t/gen3/notes.txt && %fxscale emit %t/k.cpp -o %t/gen3 --
// RUN: %exitcode %fxscale emit %t/uses.cpp -o %t/gen3 -- | FileCheck %s --check-prefix=SWAP
// RUN: grep -qx notes %t/gen3/notes.txt && test -f %t/gen3/uses_fx.c && not test -e %t/gen3/k_fx.c
// SWAP: fxscale: removed '{{.*}}gen3/k_fx.c' (an earlier emit wrote it; this one does not: another unit or a kernel gone)
// SWAP: fxscale: wrote {{[0-9]+}} files to
// SWAP: exit: 0
// RUN: %exitcode %fxscale analyze %t/k.cpp --format=json -o %t/gen -- 2>&1 | FileCheck %s --check-prefix=ADIR
// ADIR: is a directory; -o names the report file
// ADIR: exit: 2
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return 0.5 * x; }
