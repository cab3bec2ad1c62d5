// fx-unproven-range, its whole life in one place (docs/findings/fx-unproven-range.md): an
// annotated state or an fx::range assumption that intervals, affine forms and Z3 cannot
// prove (range/Analysis.cpp) is assumed and said so. A warning: exit 0, 1 under --werror;
// JSON marks the value assumed; fx-allow suppresses it with its reason. Its twin (a
// contracting filter, an assumption the range already keeps) is quiet.
// RUN: rm -rf %t && split-file %s %t
// RUN: %exitcode %fxscale analyze %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=FIRES
// FIRES: fires.cpp:6:7: warning: cannot prove 'Filter::y' stays inside the annotation [-2, 2]: the stored values' range is [-2, 2] (above it by 4.4e-16: the values reach the bound exactly, which the analysis' outward rounding cannot prove; a bound with a margin may be); the range is assumed [fx-unproven-range]
// FIRES: fires.cpp:8:60: warning: fx::range assumption not proven: the value's range is [-5, 5]; the analysis assumes it (checked at run time by the verification build) [fx-unproven-range]
// FIRES: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/fires.cpp -- 2>&1 | FileCheck %s --check-prefix=WERROR
// WERROR: exit: 1
// RUN: %fxscale analyze --format json %t/fires.cpp -- | FileCheck %s --check-prefix=JSON
// JSON: "id": "fx-unproven-range"
// JSON: "name": "Filter::y"
// JSON: "origin": "assumed"
// RUN: %exitcode %fxscale analyze --werror %t/quiet.cpp -- 2>&1 | FileCheck %s --check-prefix=QUIET -implicit-check-not='{{warning|error}}:'
// QUIET: exit: 0
// The same filter with a margin on its bound: proven.
// RUN: %exitcode %fxscale analyze %t/margin.cpp -- 2>&1 | FileCheck %s --check-prefix=MARGIN -implicit-check-not='[fx-unproven-range]'
// MARGIN: exit: 0
// RUN: %exitcode %fxscale analyze --werror %t/allowed.cpp -- 2>&1 | FileCheck %s --check-prefix=ALLOWED -implicit-check-not='warning:'
// ALLOWED: 1 finding suppressed in the source
// ALLOWED: exit: 0
//--- fires.cpp
#include "fx/annotate.h"
struct Filter { double y FX_RANGE(-2, 2); };
// y' = 0.9 y + 0.2 u stays in [-2, 2] for |u| <= 1 (0.9 * 2 + 0.2 = 2), but it reaches the
// bound exactly, which the analysis' outward rounding cannot prove: assumed, not proven
FX_KERNEL void step(Filter &f, double u FX_RANGE(-1, 1), double gain FX_RANGE(0.8, 0.9)) {
  f.y = gain * f.y + 0.2 * u;
}
FX_KERNEL double clip(double x FX_RANGE(-10, 10)) { return fx::range(x * 0.5, -1.0, 1.0); }
//--- quiet.cpp
#include "fx/annotate.h"
struct Filter { double y FX_RANGE(-2, 2); };
FX_KERNEL void step(Filter &f, double u FX_RANGE(-1, 1)) { f.y = 0.5 * f.y + 0.2 * u; }
FX_KERNEL double clip(double x FX_RANGE(-10, 10)) { return fx::range(x * 0.05, -1.0, 1.0); }
//--- margin.cpp
#include "fx/annotate.h"
struct Filter { double y FX_RANGE(-2.001, 2.001); };
FX_KERNEL void step(Filter &f, double u FX_RANGE(-1, 1), double gain FX_RANGE(0.8, 0.9)) {
  f.y = gain * f.y + 0.2 * u;
}
//--- allowed.cpp
#include "fx/annotate.h"
FX_KERNEL double clip(double x FX_RANGE(-10, 10)) {
  return fx::range(x * 0.5, -1.0, 1.0); // fx-allow(fx-unproven-range): the caller saturates x to [-2, 2]
}
