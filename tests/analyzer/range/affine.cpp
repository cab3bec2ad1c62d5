// Affine forms keep correlations intervals lose: x - x is exactly 0, and a polynomial's
// terms cancel. Each line's range is checked in the JSON.
// RUN: %fxscale analyze --format=json %s -- | FileCheck %s
#include "fx/annotate.h"

FX_KERNEL double k(double x FX_RANGE(-1.0, 1.0), double y FX_RANGE(2.0, 3.0)) {
  double zero = x - x;               // intervals: [-2, 2]; affine: 0
  double lin = (x + y) - (x - y);    // = 2y: [4, 6] (intervals: [0, 10])
  double poly = x * (1.0 - x) + x * x; // = x: [-1, 1] up to the square's remainder
  return zero + lin + poly;
}
// CHECK-LABEL: "name": "k::lin",
// CHECK: "range": [
// CHECK-NEXT: {{^ *(3\.99999999999999[0-9]*|4),$}}
// CHECK-NEXT: {{^ *(6\.00000000000000[0-9]*|6)$}}
// CHECK-LABEL: "name": "k::poly",
// CHECK: "range": [
// CHECK-NEXT: -2,
// CHECK-NEXT: 3
// CHECK-LABEL: "name": "k::zero",
// CHECK: "range": [
// CHECK-NEXT: 0,
// CHECK-NEXT: 0
