// FX_DRAW (annotations/fx/annotate.h) is checked where it is written: it must name an
// FX_KERNEL of the same file and take that kernel's parameters, each by non-const
// reference, returning void; one per kernel. Each mistake is an fx-annotation error at the
// draw function, with the declaration it should have.
// RUN: not %fxscale analyze %s -- 2>&1 | FileCheck %s
#include "fx/annotate.h"

struct S {
  double v FX_RANGE(-1.0, 1.0);
};
FX_KERNEL double k(const S &s, double x FX_RANGE(0.0, 1.0)) { return s.v * x; }
FX_DRAW(kk) void d1(S &s, double &x) { (void)s; (void)x; }
FX_DRAW(k) void d2(const S &s, double x) { (void)s; (void)x; }
FX_DRAW(k) int d3(S &s, double &x) { (void)s; (void)x; return 0; }
FX_DRAW(k) void d4(S &s, double &x) { (void)s; x = 0.5; }
FX_DRAW(k) void d5(S &s, double &x) { (void)s; x = 0.25; }
// CHECK: draw_annotation.cpp:12:18: error: FX_DRAW(kk) on 'd1': no FX_KERNEL named 'kk' is defined in this file [fx-annotation]
// CHECK: draw_annotation.cpp:13:17: error: FX_DRAW(k) on 'd2': a draw function takes the kernel's parameters, each by non-const reference, and returns void [fx-annotation]
// CHECK: draw_annotation.cpp:11:18: note: the kernel is declared here
// CHECK: note: suggested fix: declare it as void d2(S &s, double &x)
// CHECK: draw_annotation.cpp:14:16: error: FX_DRAW(k) on 'd3'
// CHECK: draw_annotation.cpp:16:17: error: a second FX_DRAW for kernel 'k' [fx-annotation]
// CHECK: draw_annotation.cpp:15:17: note: the first one is here
