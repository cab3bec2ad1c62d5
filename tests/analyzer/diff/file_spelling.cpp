// A baseline and a lock name their sources; this run's are the same files in any order and
// however spelled (./a.cpp, an absolute path), and a lock also takes a run that adds a file
// (its kernels get fresh prices, the accepted ones keep theirs). Before, another order or
// spelling was "a run of other sources", exit 2, and adding a kernel file made --lock unusable
// until the next accept. A run that drops a file is still refused.
// RUN: rm -rf %t && split-file %s %t && cd %t
// RUN: %fxscale analyze a.cpp b.cpp --baseline base.json --accept -- 2>/dev/null
// RUN: %exitcode %fxscale analyze b.cpp ./a.cpp --baseline base.json -- 2>&1 | FileCheck %s --check-prefix=SAME
// RUN: %exitcode %fxscale analyze %t/b.cpp %t/a.cpp --lock base.json --baseline base.json -- 2>&1 | FileCheck %s --check-prefix=SAME
// SAME: no change: 4 values and 0 findings as before
// SAME: exit: 0
// RUN: %exitcode %fxscale analyze a.cpp b.cpp c.cpp --lock base.json --format table -- 2>&1 | FileCheck %s --check-prefix=ADDED
// ADDED: | `ka::return` |
// ADDED: | `kc::return` |
// ADDED: exit: 0
// RUN: %exitcode %fxscale analyze a.cpp --lock base.json -- 2>&1 | FileCheck %s --check-prefix=DROPPED
// DROPPED: error: --lock base.json is a run of other sources (a.cpp, b.cpp); this run analyses a.cpp
// DROPPED: exit: 2
//--- a.cpp
#include "fx/annotate.h"
FX_KERNEL double ka(double x FX_RANGE(-1, 1)) { return 0.5 * x; }
//--- b.cpp
#include "fx/annotate.h"
FX_KERNEL double kb(double x FX_RANGE(-2, 2)) { return x * x; }
//--- c.cpp
#include "fx/annotate.h"
FX_KERNEL double kc(double x FX_RANGE(-1, 1)) { return 3 * x; }
