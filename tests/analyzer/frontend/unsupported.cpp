// Constructs outside the subset are fx-unsupported at their location; the run exits 2
// (an input error) and analyses nothing. One construct per kernel; the quiet kernel
// beside them uses only the subset.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
#include "fx/annotate.h"

struct S {
  double x FX_RANGE(-1.0, 1.0);
};

FX_KERNEL void uses_while(S &s) {
  while (s.x > 0.5)
    // CHECK: unsupported.cpp:[[@LINE-1]]:3: error: a while loop (WhileStmt) is outside the subset fxscale supports [fx-unsupported]
    s.x = s.x - 0.5;
}

FX_KERNEL void uses_break(S &s) {
  for (int i = 0; i < 4; ++i) {
    if (s.x > 0.5)
      break;
    // CHECK: unsupported.cpp:[[@LINE-1]]:7: error: break (BreakStmt) is outside the subset fxscale supports [fx-unsupported]
    s.x = s.x * 2.0;
  }
}

FX_KERNEL void uses_switch(S &s, int n FX_RANGE(0, 2)) {
  switch (n) {
  // CHECK: unsupported.cpp:[[@LINE-1]]:3: error: a switch statement (SwitchStmt) is outside the subset fxscale supports [fx-unsupported]
  case 0: s.x = 0.0; break;
  default: s.x = 1.0;
  }
}

FX_KERNEL void uses_pointer(S &s, double *p) {
  // CHECK: unsupported.cpp:[[@LINE-1]]:43: error: a parameter of type 'double *' (pass structs and arrays by reference) is outside the subset fxscale supports [fx-unsupported]
  s.x = *p;
}

FX_KERNEL void uses_variable_loop(S &s, int n FX_RANGE(0, 4)) {
  for (int i = 0; i < n; ++i)
    // CHECK: unsupported.cpp:[[@LINE-1]]:3: error: a for loop whose bound is not a constant (constant trip counts only: for (int i = A; i < B; ++i)) is outside the subset fxscale supports [fx-unsupported]
    s.x = s.x * 0.5;
}

FX_KERNEL void uses_library(S &s) {
  s.x = __builtin_tanh(s.x);
  // CHECK: unsupported.cpp:[[@LINE-1]]:9: error: the library function '__builtin_tanh' is outside the subset fxscale supports [fx-unsupported]
}

// Quiet: the subset itself (constant loop, if/else, sqrt, fmin).
FX_KERNEL void quiet(S &s) {
  for (int i = 0; i < 3; ++i)
    if (s.x > 0.0)
      s.x = s.x * 0.5;
    else
      s.x = s.x * 0.25;
}
// CHECK: exit: 2
