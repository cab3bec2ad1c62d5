// Under g++ (C++ and C) the annotations vanish and the source is plain float code, clean
// with -Wall -Wextra -Werror; the C translation unit exercises the header from C.
// RUN: g++ -std=c++17 -Wall -Wextra -Werror -pedantic -I%fx_include -c %s -o %t.o
// RUN: gcc -std=c99 -Wall -Wextra -Werror -pedantic -I%fx_include -x c -c %s -o %t.c.o
// RUN: %clangxx -x c -std=c99 -Wall -Wextra -Werror -pedantic -I%fx_include -c %s -o %t.clang.o
#include "fx/annotate.h"

struct Acc {
  double v[3] FX_RANGE(-1.0, 1.0);
};

FX_KERNEL FX_RANGE(-3.0, 3.0) double sum3(struct Acc *a) {
  double s FX_RANGE(-3.0, 3.0) = 0.0;
  int i;
  for (i = 0; i < 3; ++i)
    s += a->v[i];
#ifdef __cplusplus
  return fx::range(s, -3.0, 3.0);
#else
  return s;
#endif
}
