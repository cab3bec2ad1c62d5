// Cost.h: machine time of emitted code, read from the emitted C itself.
//
// cost::analyse parses the C files fxscale emit wrote (with Clang, against the runtime
// header they include) and counts, per function, the operations one call performs: every
// call of a runtime function (fx_mul, fx_rescale, ...) and every C operator the emitted
// code applies itself (integer arithmetic, comparisons, branches, loads and stores of
// memory, calls), loops multiplied out by their trip counts (every emitted loop has
// constant bounds) and calls of other emitted functions counted with their callee's body.
// Where a branch makes the count depend on the data, the function's figure is its most
// expensive path under the target's cycle table, and each runtime function's count has a
// lower and an upper bound over all paths (equal when the function has no branch).
//
// The operation kinds are the target format's cost keys (runtime/README.md); what each
// runtime function counts as is runtime_kinds() (documented there too). The measured
// counterpart is an instrumented run: emitted code compiled with FX_COUNT_OPS counts its
// runtime calls in fx_op_calls[] (fx_runtime.h), function by function.
#ifndef FX_COST_COST_H
#define FX_COST_COST_H

#include <llvm/Support/Error.h>

#include <map>
#include <string>
#include <vector>

namespace fx::cost {

using Counts = std::map<std::string, double>; // name -> count

// The operation kinds one call of each runtime function counts as (fx_mul: mul, ...).
const std::map<std::string, Counts> &runtime_kinds();

struct FunctionCost {
  std::string name, file; // file as given
  unsigned line = 0;
  Counts ops;          // operation kind -> count, along the most expensive path
  Counts calls;        // runtime function -> calls, along that path
  Counts calls_lo, calls_hi; // runtime function -> fewest and most calls over all paths
  double cycles = 0;      // the most expensive path
  double cycles_best = 0; // the cheapest path
  bool exact = false;     // one path only: every call performs exactly these operations
};

struct Result {
  std::vector<FunctionCost> functions; // in the order of the files, then of definition
  const FunctionCost *find(const std::string &name) const;
};

// The runtime calls one call made in an instrumented run (names[i] called calls[i] times,
// i < n: fx_op_calls and fx_op_names of fx_runtime.h) against f's bounds: "" when every
// count is within them, else a note on the first that is not.
std::string check_calls(const FunctionCost &f, const unsigned long long *calls, const char *const *names, int n);

// Cycles of an operation count under a cycle table (kind -> cycles; a kind the table does
// not give costs 0 and is listed in `missing` when it occurs).
double cycles_of(const Counts &ops, const Counts &table, std::vector<std::string> *missing = nullptr);

// Parse `files` (C99 emitted by fxscale; include_dirs for the headers they include) and cost
// each function they define under `table`. Errors (a file that does not parse, a loop without
// constant bounds, a call of a function defined in none of the files, a construct emitted
// code does not contain) name their file and line.
llvm::Expected<Result> analyse(const std::vector<std::string> &files, const std::vector<std::string> &include_dirs,
                               const Counts &table);

// Reports: a table per function (cycles, time at clock_hz when it is > 0, the operation
// kinds), and JSON (one object per function with its counts and bounds).
std::string text(const Result &r, const Counts &table, double clock_hz, const std::string &target_name);
std::string json(const Result &r, const Counts &table, double clock_hz, const std::string &target_name);

} // namespace fx::cost

#endif
