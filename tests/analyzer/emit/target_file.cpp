// --target takes a path to a target description of the user's own; every key must be known
// and every value valid, else an error at its line and column, exit 2, nothing written.
// RUN: rm -rf %t && mkdir -p %t
// RUN: sed -e 's/^name: malachite3/name: my-board/' -e 's/^rounding: nearest/rounding: truncate/' %runtime/targets/malachite3.target > %t/my.target
// RUN: %fxscale emit %s --target %t/my.target -o %t/gen -- && FileCheck %s --check-prefix=OWN < %t/gen/fx_types.h
// OWN: Target: my-board, truncat
// A typo in a cost key, a bad value, a key twice, a required key missing, no such file:
// RUN: sed -e 's/^cost_mul:/cost_mult:/' %t/my.target > %t/typo.target
// RUN: %exitcode %fxscale emit %s --target %t/typo.target -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=TYPO
// RUN: not test -e %t/gen2
// TYPO: fxscale: error: --target: {{.*}}typo.target:[[#]]:1: unknown key 'cost_mult' (known: clock_hz, {{.*}}cost_mul,
// TYPO: exit: 2
// RUN: sed -e 's/^cost_div: .*/cost_div: eight/' %t/my.target > %t/value.target
// RUN: %exitcode %fxscale verify %s --target %t/value.target -- 2>&1 | FileCheck %s --check-prefix=VALUE
// VALUE: value.target:[[#]]:11: 'cost_div' must be a number of cycles >= 0, not 'eight'
// VALUE: exit: 2
// RUN: cp %t/my.target %t/twice.target && echo "rounding: nearest" >> %t/twice.target
// RUN: %exitcode %fxscale emit %s --target %t/twice.target -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=TWICE
// TWICE: twice.target:[[#]]:1: 'rounding' given twice (first at line [[#]])
// TWICE: exit: 2
// RUN: grep -v '^rounding' %t/my.target > %t/norounding.target
// RUN: %exitcode %fxscale emit %s --target %t/norounding.target -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=MISSING
// MISSING: norounding.target: the required key 'rounding' is missing
// MISSING: exit: 2
// RUN: %exitcode %fxscale emit %s --target %t/absent.target -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=ABSENT
// ABSENT: cannot read the target description '{{.*}}absent.target'
// ABSENT: exit: 2
// RUN: %exitcode %fxscale emit %s --target nosuchboard -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=NAME
// NAME: no target description 'nosuchboard' in {{.*}}runtime/targets (give a path to use a file of your own)
// NAME: exit: 2
// RUN: sed -e 's/^word_bits: 32/word_bits: 16/' -e 's/^product_bits: 64/product_bits: 32/' %t/my.target > %t/w16.target
// RUN: %exitcode %fxscale emit %s --target %t/w16.target -o %t/gen2 -- 2>&1 | FileCheck %s --check-prefix=W16
// W16: target 'my-board' ({{.*}}w16.target): 16-bit words, 32-bit products; fxscale emits for 32-bit words with 64-bit products
// W16: exit: 2
// --rounding against the target's own rounding: the code rounds as the target does, so a
// --rounding that says otherwise is an error (it once analysed one rounding and emitted the
// other), and one that agrees is accepted.
// RUN: %exitcode %fxscale verify %s --rounding=truncate -- 2>&1 | FileCheck %s --check-prefix=CONFLICT
// CONFLICT: fxscale: --rounding=truncate, but target 'malachite3' ({{.*}}malachite3.target) rounds to nearest: verify writes code for the target's rounding
// CONFLICT-SAME: name a target that rounds so (--target truncating, or a .target file of your own)
// CONFLICT: exit: 2
// RUN: %exitcode %fxscale emit %s --rounding=nearest --target %t/my.target -o %t/gen3 -- 2>&1 | FileCheck %s --check-prefix=CONFLICT2
// RUN: not test -e %t/gen3
// CONFLICT2: --rounding=nearest, but target 'my-board' ({{.*}}my.target) rounds by truncation: emit writes
// CONFLICT2: exit: 2
// RUN: %fxscale emit %s --rounding=truncate --target truncating -o %t/gen4 -- && FileCheck %s --check-prefix=AGREE < %t/gen4/fx_types.h
// AGREE: FX_ROUND_TRUNCATE
#include "fx/annotate.h"

FX_KERNEL double k(double a FX_RANGE(-2, 2)) { return 0.5 * a * a; }
