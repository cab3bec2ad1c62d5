// An fx::range that no value of its expression can satisfy (its bounds disjoint from the
// expression's proven range) is an fx-annotation error, exit 2, as a contradicted fx::assume
// is. It was a warning ("assumption not proven") with exit 0 from analyze and emit, and the
// code was priced for [3, 4] where the value lies in [-2, 2]. Found by a newcomer's trial.
// An fx::range that overlaps the proven range, not proven, stays the warning.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/disjoint.cpp -- 2>&1 | FileCheck %s
// CHECK: disjoint.cpp:3:14: error: fx::range [3, 4] contradicts the value's range [-2, 2]: no value it can take lies inside it{{.*}}[fx-annotation]
// CHECK: exit: 2
// RUN: %exitcode %fxscale emit -o %t/gen %t/disjoint.cpp -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: exit: 2
// RUN: test ! -e %t/gen
// RUN: %exitcode %fxscale analyze %t/overlap.cpp -- 2>&1 | FileCheck %s --check-prefix=OVERLAP --implicit-check-not='[fx-annotation]'
// OVERLAP: overlap.cpp:3:14: warning: fx::range assumption not proven: the value's range is [-2, 2]
// OVERLAP: exit: 0
//--- disjoint.cpp
#include "fx/annotate.h"
FX_KERNEL double r1(double x FX_RANGE(-1.0, 1.0)) {
  double y = fx::range(x * 2.0, 3.0, 4.0);
  return y + 1.0;
}
//--- overlap.cpp
#include "fx/annotate.h"
FX_KERNEL double r1(double x FX_RANGE(-1.0, 1.0)) {
  double y = fx::range(x * 2.0, 1.5, 4.0);
  return y + 1.0;
}
