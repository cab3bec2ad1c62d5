// Double words (FX_WIDE, runtime/fx_runtime.h): a value held in an int64_t of 62 bits and a
// sign, priced as a 63-bit word. The accumulator of four squares over [0, 2.56e8] gets 2^-34
// (2.56e8 / 2^-34 = 4.4e18 <= 2^62) where one word gives 2^-3, and its bound drops from
// 0.43 (four roundings at 2^-3) to the inputs' quantisation carried through the squares.
// The products feeding it are formed in the double word. emit refuses double words (not
// written yet), exit 2, writing nothing; bad uses of FX_WIDE are fx-annotation at their line.
// RUN: rm -rf %t && split-file %s %t
// RUN: %fxscale analyze --format=json %t/acc.cpp -- | FileCheck %s --check-prefix=WIDE
// WIDE:      "error": 0.122070312
// WIDE:      "name": "gain::pp",
// WIDE:      "price": 5.8207660913467407e-11,
// WIDE-NEXT: "q_format": "Q29.34",
// WIDE:      "word_bits": 64
// RUN: sed 's/ FX_WIDE//' %t/acc.cpp > %t/narrow.cpp
// RUN: %fxscale analyze --format=json %t/narrow.cpp -- | FileCheck %s --check-prefix=NARROW
// NARROW:      "error": 0.43457031
// NARROW:      "name": "gain::pp",
// NARROW:      "price": 0.125,
// NARROW-NEXT: "q_format": "Q28.3",
// NARROW:      "word_bits": 32
// RUN: %exitcode %fxscale emit %t/acc.cpp -o %t/out -- 2>&1 | FileCheck %s --check-prefix=EMIT
// EMIT: acc.cpp:6:13: error: emit: 'gain::pp' is a double word (FX_WIDE): fxscale analyses and prices double words, but does not emit them yet [fx-unsupported]
// EMIT: exit: 2
// RUN: not ls %t/out
// RUN: %exitcode %fxscale analyze %t/bad.cpp -- 2>&1 | FileCheck %s --check-prefix=BAD
// BAD: bad.cpp:3:9: error: FX_WIDE on 'Io::n', an integer: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:4:13: error: FX_WIDE on 'Io::flag', a bool: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:5:16: error: FX_WIDE on 'Io::pulse', which has a dictated price: FX_PRICE fixes a 32-bit interface, and a double word takes the price fxscale chooses [fx-annotation]
// BAD: bad.cpp:5:16: note: suggested fix: keep one of FX_WIDE and FX_PRICE
// BAD: bad.cpp:10:9: error: FX_WIDE on 'k::i', an integer: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:14:11: error: FX_WIDE on 'nothing', a function returning nothing: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:16:28: error: FX_WIDE on 'k2::io', a struct: only a real value can be held in a double word [fx-annotation]
// BAD: bad.cpp:16:28: note: suggested fix: put FX_WIDE on the struct's real fields that need it
// BAD: exit: 2
// RUN: %exitcode %fxscale analyze %t/args.cpp -- 2>&1 | FileCheck %s --check-prefix=ARGS
// ARGS: args.cpp:2:59: error: fx.wide takes no arguments [fx-annotation]
// ARGS: exit: 2
//--- acc.cpp
#include "fx/annotate.h"
struct In {
  double phi[4] FX_RANGE(-8000, 8000);
};
FX_KERNEL double gain(const In &in) {
  double pp FX_WIDE = 0.0;
  for (int j = 0; j < 4; ++j)
    pp += in.phi[j] * in.phi[j];
  return 1.0 / (pp + 1.0);
}
//--- bad.cpp
#include "fx/annotate.h"
struct Io {
  int n FX_WIDE FX_RANGE(0, 10);
  bool flag FX_WIDE;
  double pulse FX_WIDE FX_PRICE(1e-6) FX_RANGE(-1.0, 1.0);
  double x FX_RANGE(-1.0, 1.0);
};
FX_KERNEL double k(Io &io);
FX_KERNEL double k(Io &io) {
  int i FX_WIDE = io.n;
  io.x = io.x * 0.5 * i;
  return io.x + io.pulse + (io.flag ? 1.0 : 0.0);
}
FX_KERNEL FX_WIDE void nothing(Io &io);
FX_KERNEL void nothing(Io &io) { io.x = 0.0; }
FX_KERNEL double k2(Io &io FX_WIDE) { return io.x; }
//--- args.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(0, 1) __attribute__((annotate("fx.wide", 3)))) { return x; }
