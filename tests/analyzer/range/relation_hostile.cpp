// fx::assume where it cannot help, or barely: a relation that reads a value before it is
// set, or an element at an index the analysis does not know, is reported as not used (it
// neither proves nor narrows anything); an integer bound narrows with the integer's gap
// (n < 5: n <= 4) and the value's origin names the relation; a square bound narrows |x| to
// the root (t * t <= 0.25: |t| <= 0.5); a high-degree relation the ranges already imply is
// proven quietly.
// RUN: %exitcode %fxscale analyze %s -- 2>&1 | FileCheck %s -implicit-check-not='{{warning|error}}:'
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s --check-prefix=JSON
#include "fx/annotate.h"

FX_KERNEL double h1(double a FX_RANGE(-2, 2), int n FX_RANGE(0, 10)) {
  double u;
  fx::assume(u < 1.0);
  // CHECK: relation_hostile.cpp:[[@LINE-1]]:3: warning: fx::assume is not used: the analysis cannot tie it to the values it reads
  u = a;
  fx::assume(n < 5);
  // CHECK: relation_hostile.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven
  double t = a * 0.5;
  fx::assume(t * t <= 0.25);
  // CHECK: relation_hostile.cpp:[[@LINE-1]]:3: warning: fx::assume relation not proven
  double w = t;
  return u + n + w;
}

FX_KERNEL double h2(double a FX_RANGE(-1, 1)) {
  fx::assume(a <= a && a * a * a * a * a * a * a * a <= 1.0);
  return a;
}

FX_KERNEL double h3(double a FX_RANGE(-1, 1), int k FX_RANGE(0, 3)) {
  double arr[4];
  for (int i = 0; i < 4; ++i)
    arr[i] = a * i;
  fx::assume(arr[k] <= 0.5);
  // CHECK: relation_hostile.cpp:[[@LINE-1]]:3: warning: fx::assume is not used
  return arr[k];
}
// CHECK: exit: 0

// JSON-LABEL: "name": "h1::n",
// JSON: "origin": "assumed",
// JSON-NEXT: "origin_reason": "rests on the fx::assume relation at {{.*}}relation_hostile.cpp:{{[0-9]+}}:
// JSON: "range": [
// JSON-NEXT: 0,
// JSON-NEXT: 4
// JSON-LABEL: "name": "h1::w",
// JSON: "origin": "assumed",
// JSON: "range": [
// JSON-NEXT: -0.5,
// JSON-NEXT: 0.5
// JSON-LABEL: "name": "h3::return",
// JSON: "origin": "proven",
// JSON: "range": [
// JSON-NEXT: -3,
// JSON-NEXT: 3
