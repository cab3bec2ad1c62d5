// Where C++ and the emitted C would part: two functions of one name (overloads, or one name in
// two namespaces) would be two C functions of that name; unsigned subtraction wraps in C++ but
// not in the emitted signed words. Both are fx-unsupported at their line, exit 2. A
// prototype's annotations count (the header declares, a source file defines); two different
// annotations of one parameter are an error.
// RUN: split-file %s %t
// RUN: %exitcode %fxscale analyze %t/overload.cpp -- 2>&1 | FileCheck %s --check-prefix=OVER
// OVER: overload.cpp:4:18: error: a second function named 'k' (the other is at {{.*}}overload.cpp:3:18): the emitted C has one function of each name
// OVER: exit: 2
// RUN: %exitcode %fxscale analyze %t/namespaces.cpp -- 2>&1 | FileCheck %s --check-prefix=NS
// NS: namespaces.cpp:3:29: error: a second function named 'half' (the other is at {{.*}}namespaces.cpp:2:22)
// NS: exit: 2
// RUN: %exitcode %fxscale analyze %t/unsigned.cpp -- 2>&1 | FileCheck %s --check-prefix=UNS --implicit-check-not=error:
// UNS: unsigned.cpp:4:12: error: unsigned subtraction or negation (it wraps modulo 2^N in C++; the emitted C computes in signed words)
// UNS: exit: 2
// RUN: %exitcode %fxscale analyze %t/unsigned_ok.cpp -- 2>&1 | FileCheck %s --check-prefix=UNSOK --implicit-check-not=error:
// UNSOK: exit: 0
// RUN: %exitcode %fxscale analyze %t/prototype.cpp --format json -- 2>&1 | FileCheck %s --check-prefix=PROTO --implicit-check-not=error:
// PROTO: "name": "k::x",
// PROTO: exit: 0
// RUN: %exitcode %fxscale analyze %t/conflict.cpp -- 2>&1 | FileCheck %s --check-prefix=CONFLICT
// CONFLICT: conflict.cpp:2:27: error: parameter 'x' is annotated differently here and at {{.*}}conflict.cpp:3:17 [fx-annotation]
// CONFLICT: exit: 2

//--- overload.cpp
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return x; }
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0), double y FX_RANGE(-1.0, 1.0)) { return x + y; }

//--- namespaces.cpp
#include "fx/annotate.h"
namespace a { double half(double x) { return 0.5 * x; } }
namespace b { inline double half(double x) { return 0.25 * x; } }
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0)) { return a::half(x) + b::half(x); }

//--- unsigned.cpp
#include "fx/annotate.h"

FX_KERNEL int k(unsigned n FX_RANGE(0, 10)) {
  return n - 5u;
}

//--- unsigned_ok.cpp
#include "fx/annotate.h"
// unsigned counters and indices, added to and compared: no wrap, the same in C
FX_KERNEL double k(const double (&v)[4] FX_RANGE(-1.0, 1.0)) {
  double s = 0.0;
  for (unsigned i = 0; i + 1 < 4u; ++i)
    s += v[i + 1] * (i + 2u);
  return s;
}

//--- prototype.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0));
double k(double x) { return 3.0 * x; }

//--- conflict.cpp
#include "fx/annotate.h"
FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0));
double k(double x FX_RANGE(-2.0, 2.0)) { return 3.0 * x; }
