// State no kernel initialises gets the host's values, so it keeps its annotation: the hull
// of what the kernels store into it is used only for a state cell some kernel writes on
// every path before reading it (an initialiser; architecture.md: a refinement may narrow a
// range only where no value can come from outside it). Found by the seventh newcomer's
// trial: `mode` annotated [0, 2] but only ever set to 1 was analysed as [1, 1], its
// `mode == 0` arm emitted as never executed, and with the host's initial 0 the fixed-point
// result was 0.44 from the float one against a bound of 7e-10, with exit 0 and verify clean
// (verify drew inside [1, 1]); a counter `if (n < 100) n = n + 1; return 3 / n` was priced
// for [0.03, 1.5] and overflowed at n = 0.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze %t/u.cpp --format table -- 2>/dev/null | FileCheck %s --check-prefix=HOST
// HOST: | `inv::return` | [0.03, 3] | proven | 2^-29 |
// RUN: %fxscale analyze %t/u.cpp --format json -- | python3 -c "import json,sys; d={v['name']: v['range'] for v in json.load(sys.stdin)['values']}; print(d['Ctl::mode'], d['Ctl::g'], d['Cnt::n'])" | FileCheck %s --check-prefix=ANNOT
// ANNOT: [0, 2] [0, 2] [0, 100]
// RUN: %fxscale emit %t/u.cpp -o %t/out -- > %t/emit.log && FileCheck %s --check-prefix=EMIT --implicit-check-not="never executed" < %t/out/ctl_fx.c
// EMIT: int32_t run(struct Ctl *c, int32_t x)
// The host's 0 is a value the analysis covers: verify runs it and the result is within its bound.
// RUN: printf 'kernel,Ctl::mode,Ctl::g,run::x\nrun,0,0,0.3\nrun,0,1.5,-0.7\n' > %t/in.csv
// RUN: %fxscale verify %t/u.cpp --kernels=run --inputs %t/in.csv -- | FileCheck %s --check-prefix=VERIFY
// VERIFY: verify: clean
// With an initialiser the hull of the stores is used (the host calls init first: the
// kernels alone set the state).
// RUN: %fxscale analyze %t/init.cpp --format json -- | python3 -c "import json,sys; d={v['name']: v['range'] for v in json.load(sys.stdin)['values']}; print(d['Ctl::mode'], d['Ctl::g'])" | FileCheck %s --check-prefix=INIT
// INIT: [1, 1] [1, 1]
// A kernel that writes the cell only on some paths, or reads it first, does not initialise it.
// RUN: %fxscale analyze %t/partial.cpp --format json -- | python3 -c "import json,sys; d={v['name']: v['range'] for v in json.load(sys.stdin)['values']}; print(d['Ctl::mode'], d['Ctl::g'])" | FileCheck %s --check-prefix=PARTIAL
// PARTIAL: [0, 2] [0, 2]
// A kernel that reads the state through a const reference reads the host's value as well.
// RUN: %fxscale analyze %t/reader.cpp --format json -- | python3 -c "import json,sys; d={v['name']: v['range'] for v in json.load(sys.stdin)['values']}; print(d['Lvl::g'], d['look::return'])" | FileCheck %s --check-prefix=READER
// READER: [0, 2] [0, 2]

//--- ctl.h
#include "fx/annotate.h"
struct Ctl {
  int mode FX_RANGE(0, 2);
  double g FX_RANGE(0.0, 2.0);
};
FX_KERNEL double run(Ctl &c, double x FX_RANGE(-1, 1)) {
  double y;
  if (c.mode == 0) {
    y = 0.1 * x;
  } else {
    y = 0.9 * x;
  }
  if (c.g < 0.5)
    y = y * 0.5;
  if (x > 0.5) {
    c.mode = 1;
    c.g = 1.0;
  }
  return y;
}
//--- u.cpp
#include "ctl.h"
struct Cnt {
  int n FX_RANGE(0, 100);
};
FX_KERNEL double inv(Cnt &c) {
  if (c.n < 100)
    c.n = c.n + 1;
  return 3.0 / c.n;
}
//--- init.cpp
#include "ctl.h"
FX_KERNEL void init(Ctl &c) {
  c.mode = 1;
  c.g = 1.0;
}
//--- partial.cpp
#include "ctl.h"
FX_KERNEL void poke(Ctl &c, double x FX_RANGE(-1, 1)) {
  if (x > 0.0)
    c.mode = 1;
  c.g = c.g > 1.0 ? 1.0 : c.g;
}
//--- reader.cpp
#include "fx/annotate.h"
struct Lvl {
  double g FX_RANGE(0.0, 2.0);
};
FX_KERNEL void set(Lvl &l, double x FX_RANGE(-1, 1)) {
  if (x > 0.5)
    l.g = 1.0;
}
FX_KERNEL double look(const Lvl &l) { return l.g; }
