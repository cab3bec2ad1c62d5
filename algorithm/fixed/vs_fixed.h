// vs_fixed.h: the VS algorithm's emitted fixed-point code (split estimator, generated at
// build time by `fxscale emit`) as an implementation the simulation drives: physical values
// are converted to raw integers at the price sheet's prices on the way in, and back on the
// way out; everything in between is the emitted C.
#ifndef FX_ALGORITHM_VS_FIXED_H
#define FX_ALGORITHM_VS_FIXED_H

#include "sim.h"

#include <functional>
#include <memory>
#include <string>

struct VsConfig; // the emitted C struct (vs_emitted/fx_types.h)

namespace vsfixed {

// The configuration in the emitted code's representation: every real at its price.
void to_fixed(const vs::VsConfig &c, struct ::VsConfig *out);

std::unique_ptr<vssim::Impl> make_fixed();
// The same, stepping block by block (the dispatcher vs_step_split, written out here with the
// emitted blocks: the state's restart "4.0s" and 4.0 when an interval begins, 4.1, 4.2 and 4.3
// when a cycle is complete, the
// final correction "4.3f" and the output "4.3o") and calling `around(block, false)` before and
// `around(block, true)` after each block's emitted function: a measurement hook
// (bench/vs_table3_main.cpp). A test holds it to vs_step_split's results.
using BlockHook = std::function<void(const char *block, bool after)>;
std::unique_ptr<vssim::Impl> make_fixed_by_block(BlockHook around);
// Counters of the checked build (fx_runtime.h): overflows and fx::range violations since
// the last reset. The emitted code is not thread-safe through these counters: fixed runs
// use one thread.
long overflows();
long assumption_violations();
void reset_counters();
// Where the first overflow and the first violated fx::range since the reset happened: the
// source line the emitted statement comes from and the emitted file's line
// ("vs_split.cpp:73 (vs_split_fx.c:88)"), or "" when there was none.
std::string first_overflow_site();
std::string first_violation_site();

} // namespace vsfixed

#endif
