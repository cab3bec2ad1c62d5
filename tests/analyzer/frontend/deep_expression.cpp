// A 20,000-term sum (clang parses it) is refused at its line instead of overflowing the
// stack of the analysis; a 140-term one is analysed, emitted and verified.
// RUN: python3 -c "print('#include \"fx/annotate.h\"\nFX_KERNEL double s(double x FX_RANGE(-1, 1)) { return ' + ' + '.join(['x'] * 20000) + '; }')" > %t.deep.cpp
// RUN: %exitcode %fxscale analyze %t.deep.cpp -- 2>&1 | FileCheck %s --check-prefix=DEEP
// DEEP: error: an expression nested more than 300 levels deep is outside the subset fxscale supports [fx-unsupported]
// DEEP: exit: 2
// RUN: python3 -c "print('#include \"fx/annotate.h\"\nFX_KERNEL double s(double x FX_RANGE(-1, 1), double y FX_RANGE(-3, 3)) { return ' + ' + '.join(['x * 0.01', 'y'] * 70) + '; }')" > %t.long.cpp
// RUN: %exitcode %fxscale verify %t.long.cpp --trials=50 -- 2>&1 | FileCheck %s --check-prefix=LONG
// LONG: verify: clean
// LONG: exit: 0
