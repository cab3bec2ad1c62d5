// Suppress.h: per-site suppression of a finding in the source, counted, never silent.
//
//   y = a + b;  // fx-allow(fx-precision-loss): b is below the sensor's noise
//   // fx-allow(fx-dynamic-range): the gain schedule is checked in flight
//   k = 1.0 / (p + r);
//
// A comment that begins with `fx-allow(ID): reason` suppresses the findings of that ID on its own line, or,
// when the comment stands alone on its line, on the next line. A suppressed finding stays in
// every report: JSON and SARIF list it with its justification (SARIF `suppressions`, kind
// inSource), the text report counts it, and it no longer counts for the exit status. What
// cannot be suppressed, at the comment's place: an unknown ID or a missing reason
// (fx-annotation errors, exit 2 as for any malformed annotation), an error-level finding (the code would be wrong: the finding stands,
// with an fx-annotation error naming the comment); an fx-allow that suppresses nothing is an
// fx-annotation warning.
#ifndef FX_DRIVER_SUPPRESS_H
#define FX_DRIVER_SUPPRESS_H

#include "ir/Diag.h"

namespace fx::driver {

// Reads the module's files and marks the findings that an fx-allow comment suppresses;
// returns how many it marked. `malformed` is set when a comment names no finding or gives
// no reason: a malformed annotation, which makes the input an input error (exit 2).
int apply_suppressions(const ir::Module &m, DiagList &diags, bool &malformed);

} // namespace fx::driver

#endif
