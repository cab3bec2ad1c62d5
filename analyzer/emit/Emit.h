// Emit.h: scaled C99 from the analysed IR.
//
// In: the IR, its ranges and a price plan without error-level findings. Out: files (name,
// text), byte-identical for the same input:
//   fx_types.h        the structs with int32_t fields, every field's price (a table of
//                     doubles per field, for the integrator's conversions), exponent tables
//                     where an array's elements have different prices;
//   <unit>_fx.h/.c    per translation unit, its functions with their names and block
//                     structure: loops kept (one price per operation; per-element prices
//                     through exponent tables), each statement preceded by its source line;
//   prices.md/.csv    the price sheet: value, range, price, integer range, headroom, error.
// Arithmetic goes through runtime/fx_runtime.h (rounding shifts, 64-bit products, divide
// with pre-shift, sqrt/sin/cos), so the emitted code is defined behaviour in C99.
#ifndef FX_EMIT_EMIT_H
#define FX_EMIT_EMIT_H

#include "ir/Diag.h"
#include "range/Analysis.h"
#include "scale/Scale.h"

#include <string>
#include <vector>

namespace fx::emit {

// The note each emitted unit writes after its rounding symbol (`fx_rounding_<unit> =
// &FX_RUNTIME_ROUNDING; /* NOTE */`), by the target's rounding; `fxscale cost` reads it back
// (driver::emitted_for).
inline constexpr const char kNearestNote[] = "fx_runtime.c built to round to nearest (FX_ROUND_NEAREST)";
inline constexpr const char kTruncateNote[] = "fx_runtime.c built to truncate (-DFX_ROUNDING=FX_ROUND_TRUNCATE)";

struct File {
  std::string name;
  std::string text;
};

struct Options {
  std::string target = "malachite3";
  scale::Rounding rounding = scale::Rounding::Nearest;
  // The input sources: each gets its unit (<stem>_fx.c, <stem>_fx.h) even when none of its
  // functions is emitted, so that a build system knows the outputs from the inputs alone.
  std::vector<std::string> sources;
  // Compute a common subexpression once, and a loop-invariant value before its loop
  // (emit/Reuse.cpp); off, every expression is computed where the source computes it.
  bool reuse = true;
  // Unroll each innermost loop of at most this many iterations (0: every loop kept): each
  // iteration a block, the induction variable a constant in it, so that per-element prices
  // become constant shifts and the loop's own counting goes.
  int unroll = 0;
};

// Returns the files, or the findings that prevent them (a construct the emitter cannot
// express: fx::FindingsError, rendered by the driver).
llvm::Expected<std::vector<File>> emit(const ir::Module &m, const ranges::Result &r, const scale::Plan &plan,
                                       const Options &opt);

} // namespace fx::emit

#endif
