// Price selection: the finest power of two whose raw maximum fits 2^31 - 1 (with half an
// LSB of rounding headroom), dictated prices kept as given, integers at price 1.
// RUN: %fxscale analyze --format=table %s -- | FileCheck %s
#include "fx/annotate.h"

struct Io {
  double angle FX_RANGE(-0.24, 0.24);             // 0.24 / 2^-33 = 2.06e9 < 2^31 - 1
  double one FX_RANGE(-1.0, 1.0);                 // 1.0 needs Q1.30, not Q0.31
  double pulse FX_PRICE(1e-6) FX_RANGE(-1.0, 1.0); // dictated, not a power of two
};

FX_KERNEL double k(const Io &io) { return io.angle + io.one + io.pulse; }
// CHECK: | `Io::angle` | [-0.24, 0.24] | proven | 2^-33 | Q-2.33 |
// CHECK: | `Io::one` | [-1, 1] | proven | 2^-30 | Q1.30 |
// CHECK: | `Io::pulse` | [-1, 1] | proven | 1e-06 (dictated) | - |
