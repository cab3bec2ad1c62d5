// A dictated price that cannot hold its range is an fx-overflow error (exit 1); the same
// range at a coarser dictated price is quiet.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

struct Io {
  double fine FX_PRICE(1e-10) FX_RANGE(-1.0, 1.0);
  // CHECK: dictated_overflow.cpp:[[@LINE-1]]:15: error: 'Io::fine' with range [-1, 1] does not fit a 32-bit word at its dictated price 1e-10 (needs 35 bits) [fx-overflow]
  double coarse FX_PRICE(1e-9) FX_RANGE(-1.0, 1.0); // 1e9 < 2^31 - 1: quiet
};

FX_KERNEL double k(const Io &io) { return io.fine * io.coarse; }
// CHECK: exit: 1
