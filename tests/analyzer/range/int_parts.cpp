// An integer truncated from a real (`int i = (int)s;`) is analysed value by value: the
// statements after it once per value v of i, with s in the reals that truncate to v
// (range/Parts.cpp). A table's linear interpolation is then bounded per segment: t = s - i in
// [0, 1] and the result inside the table (before: t in [-9, 9.9], the result [-49.5, 58.95],
// an fx-unproven-range warning on the return, and every index fx-domain: the emitted code
// was refused). Where rounding carries s across a boundary the fixed-point code reads the
// neighbouring segment; the error bound covers that jump: near zero for the continuous
// interpolation, the table's largest step for a step table (1.8 = 2 (4.5 - 3.6)), and 2 for
// t * t + i, which jumps at -1. t itself differs by up to 1 there (s - i with the other i),
// and its bound says so. Found by a newcomer's trial (the table idiom).
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/table.cpp --format table -- 2>&1 | FileCheck %s --implicit-check-not='[fx-'
// CHECK: | `frac::return` | [-4, 4.25] | proven | {{.*}} | 2.0000000{{[0-9]*}} | interval |
// CHECK: | `frac::t` | [-1, 1] | proven |
// CHECK: | `lookup::return` | [0, 5.4] | proven | {{.*}} | 2.98{{[0-9]*}}e-08 | interval |
// CHECK: | `lookup::t` | [0, 1] | proven | {{.*}} | 1.0000000{{[0-9]*}} | interval |
// CHECK: | `step::return` | [0, 9] | proven | {{.*}} | 1.800000{{[0-9]*}} | interval |
// CHECK: exit: 0
// Verify on inputs a few LSBs either side of every boundary (where the fixed-point index
// moves), both roundings: no difference above its bound; the step table's reach its jump.
// RUN: %exitcode %fxscale verify %t/table.cpp --inputs %t/edges.csv -- 2>&1 | FileCheck %s --check-prefix=EDGES
// RUN: %exitcode %fxscale verify %t/table.cpp --inputs %t/edges.csv --target truncating -- 2>&1 | FileCheck %s --check-prefix=EDGES
// EDGES: | `lookup` | 8 | 8 | 0 |
// EDGES: | `step` | 12 | 12 | 0 | {{[^|]*}} | {{[^|]*}} | {{0\.[2-9]|1\.[0-9]}}
// EDGES: | `frac` | 12 | 12 | 0 | {{[^|]*}} | {{[^|]*}} | {{1\.[0-9]|2}}
// EDGES: verify: clean
// EDGES: exit: 0
// A part that raises a finding (1 / t: t reaches 0) would describe that part alone ([0, 1]):
// those statements are analysed as a whole, as before, and the finding names the whole range.
// RUN: %exitcode %fxscale analyze %t/whole.cpp -- 2>&1 | FileCheck %s --check-prefix=WHOLE
// WHOLE: whole.cpp:7:24: error: divisor range [-9, 9.9] contains zero [fx-domain]
// WHOLE: exit: 1
//--- table.cpp
#include "fx/annotate.h"
static const double kTab[11] = {0.0, 0.1, 0.3, 0.6, 1.0, 1.5, 2.1, 2.8, 3.6, 4.5, 5.5};
FX_KERNEL double lookup(double x FX_RANGE(0.0, 0.99)) {
  const double s = x * 10.0;
  int i = (int)s;
  if (i > 9)
    i = 9;
  const double t = s - i;
  return kTab[i] + t * (kTab[i + 1] - kTab[i]);
}
FX_KERNEL double step(double x FX_RANGE(-0.5, 0.99)) {
  const double s = x * 10.0;
  int i = (int)s;
  if (i < 0)
    i = -i;
  return kTab[i] * 2.0;
}
FX_KERNEL double frac(double x FX_RANGE(-3.0, 3.0)) {
  const double s = x * 1.5;
  int i = (int)s;
  const double t = s - i;
  return t * t + i;
}
//--- edges.csv
kernel,lookup::x,step::x,frac::x
lookup,0.29999999860301613,,
lookup,0.2999999995343387,,
lookup,0.30000000046566128,,
lookup,0.30000000139698385,,
lookup,0.89999999860301616,,
lookup,0.89999999953433873,,
lookup,0.90000000046566131,,
lookup,0.90000000139698388,,
step,,0.89999999860301616,
step,,0.89999999953433873,
step,,0.90000000046566131,
step,,0.90000000139698388,
step,,0.79999999860301618,
step,,0.79999999953433876,
step,,0.80000000046566133,
step,,0.80000000139698391,
step,,-0.10000000139698387,
step,,-0.10000000046566129,
step,,-0.099999999534338718,
step,,-0.099999998603016144,
frac,,,-0.66666666946063435
frac,,,-0.6666666675979892
frac,,,-0.66666666573534406
frac,,,-0.66666666387269891
frac,,,0.66666666387269891
frac,,,0.66666666573534406
frac,,,0.6666666675979892
frac,,,0.66666666946063435
frac,,,1.9999999972060323
frac,,,1.9999999990686774
frac,,,2.0000000009313226
frac,,,2.0000000027939677
//--- whole.cpp
#include "fx/annotate.h"
static const double kTab[11] = {0.0, 0.1, 0.3, 0.6, 1.0, 1.5, 2.1, 2.8, 3.6, 4.5, 5.5};
FX_KERNEL double inverse(double x FX_RANGE(0.0, 0.99)) {
  const double s = x * 10.0;
  int i = (int)s;
  const double t = s - i;
  return kTab[i] + 1.0 / t;
}
