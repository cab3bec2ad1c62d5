// Verify.h: `fxscale verify`: the emitted fixed-point code against its float original.
//
// Independent of the analysis it checks (architecture.md, stage 9). Per kernel and trial:
//   inputs   real values drawn inside the annotations (the contract; the first two trials at
//            the ranges' ends), off the price grid; state inside the invariant the analysis
//            proved for it (the hull of the kernels' stores), else its annotation; or given
//            in a CSV file (one call per line). The fixed code gets them quantised by the
//            target's rounding, as a converter would.
//   runs     the emitted C built in the runtime's checked mode (dlopen); the float original
//            compiled from the user's own sources by a real C++ compiler (-ffp-contract=off);
//            fxscale's interpreter of the IR in double (compared with the compiled original:
//            a lowering bug shows as a difference) and in long double (the exact reference
//            the error bounds are stated against); afterwards every call again in a UBSan
//            build of the emitted code (trapping, in a child process).
//   checks   every result and state cell: |fixed − exact| against its static error bound,
//            the exact and float values inside their static ranges, the fixed value inside
//            its fixed-point range, overflows counted by the checked build, fx::range checks
//            failing in the fixed code, the compiled original against the IR, UBSan traps.
// A trial whose inputs break an fx::range or fx::assume (in the exact reference) is rejected: the
// assumption rules it out; such trials are counted apart, and a kernel whose trials were all
// rejected is a failure (it was not tested). What verify does not prove: it samples; the
// error bounds and ranges are proven by the analysis, verify only fails to refute them.
#ifndef FX_VERIFY_VERIFY_H
#define FX_VERIFY_VERIFY_H

#include "emit/Emit.h"
#include "ir/IR.h"
#include "range/Analysis.h"
#include "scale/Scale.h"

#include "llvm/Support/Error.h"

#include <functional>
#include <string>
#include <vector>

namespace fx::verify {

// What verify reads of an analysis: the IR, its ranges, the plan of scale and the pricing
// the roundoff used (the driver's Analysis holds them; verify does not depend on the driver).
struct Analysed {
  ir::Module *m; // non-const: struct_type() interns the type of a struct it is asked for
  const ranges::Result &r;
  const scale::Plan &plan;
  const scale::Pricing &pricing;
};

// The cells of a struct, in the IR's cell order (which the emitted int32_t structs keep),
// with the names the interpreter and the analysis use.
struct CellMap {
  std::vector<std::string> path; // below the object: "w[2]", "xhat.alpha[1]"
  std::vector<int> key;           // analysis key (-1: never seen)
  std::vector<double> price;      // the key's price (1 for integers)
  std::vector<bool> real;
  std::vector<bool> wide;         // held in a double word (int64_t) in the emitted struct
};
CellMap cells_of(const Analysed &a, const std::string &struct_name);
// A reference parameter's cells: a struct's as above, or a scalar's or an array's own.
CellMap cells_of(const Analysed &a, const ir::Var *param);

// The range an input or state cell (analysis key) holds on entry to a kernel: what the
// analysis started it from (the refined entry of state, else the annotation). False for a
// value a kernel computes before reading it.
// caller: a by-value parameter's cell (the caller's value: always its annotation)
bool entry_range(const Analysed &a, int key, double &lo, double &hi, bool caller = false);

// Why a kernel cannot be called with drawn arguments (empty: it can): a value parameter that
// is not a scalar.
std::string unsupported_params(const ir::Function &fn);

struct Options {
  int trials = 1000;
  unsigned seed = 1;
  std::string cc = "cc";    // C compiler for the emitted code
  std::string runtime_dir;  // runtime/ (fx_runtime.h, fx_runtime.c)
  std::string work_dir;     // where the emitted code is built (a fresh temporary if empty)
  std::string inputs_csv;   // given inputs, one call per line (see read_inputs in Verify.cpp)
  // The float original compiled from the user's sources (empty: fxscale's interpreter of the
  // IR stands in, as in the benchmarks that build the VS code themselves).
  std::vector<std::string> sources;
  std::vector<std::vector<std::string>> source_flags; // per source: -I, -D, -std ... as analysed
  std::string cxx = "c++";
  std::string annotations_dir;
  bool ubsan = true; // replay every call in a UBSan build (trap on the first undefined behaviour)
  std::function<void(const std::string &)> progress; // called as each build and kernel starts
};

struct KernelReport {
  std::string name;
  std::string skipped; // non-empty: why the kernel was not run
  // Not run because verify cannot drive it (a parameter form its wrapper does not support, no
  // entry in the built code): its emitted code is unchecked, so the report is not clean. A
  // kernel the user's inputs file gives no rows is skipped by request and does not count.
  bool unverifiable = false;
  long trials = 0, compared = 0;
  long above_bound = 0;      // |fixed − exact| above the static error bound
  double worst_ratio = 0;    // largest |fixed − exact| / bound
  std::string worst_ratio_cell;
  double worst_lsb = 0;      // largest |fixed − exact| in LSBs of the cell's price
  std::string worst_lsb_cell;
  double worst_float_diff = 0; // largest |fixed − float|, physical units
  std::string worst_float_cell;
  long outside_range = 0;    // float or fixed values outside their static range (proven cells)
  std::string outside_note;  // the first of them: "`St::b`, fixed value 2.03 outside [-1.94, 1.94]"
  long overflows = 0;        // counted by the checked build
  std::string overflow_at;   // where the first one happened: "src.cpp:73 (unit_fx.c:88)"
  std::string assume_at;     // where the emitted code first broke an fx::range
  long assume_fixed = 0;     // fx::range violations, fixed code
  long long assume_float = 0; // fx::range violations, exact reference
  long assume_trials = 0;    // trials whose inputs break an fx::range (not compared)
  std::string draw;          // the kernel's FX_DRAW function ("" when none)
  long draw_rejected = 0;    // trials the draw function moved outside an annotation (not compared)
  long lowering_mismatch = 0; // the compiled original differs from fxscale's IR in double
  double worst_lowering = 0;
  std::string worst_lowering_cell;
  std::string reference;     // "compiled" (the user's C++, a real compiler) or "interpreter"
  bool ub = false;           // the UBSan build trapped
  std::string ub_note;
  // Runtime calls of each call, counted by the instrumented build (FX_COUNT_OPS), against
  // the bounds `fxscale cost` derives from the emitted code without running it.
  long ops_checked = 0, ops_outside = 0;
  bool ops_exact = false;    // the kernel has one path: counts must match exactly
  std::string ops_note;      // the first count outside its bounds
  // trials compared: those neither an fx::range nor the draw function rejected
  long compared_trials() const { return trials - assume_trials - draw_rejected; }
  // compared on under a tenth of its trials (every one rejected included): too little
  // evidence to call it clean; most of the annotated inputs break an assumption
  bool thin() const { return trials > 0 && compared_trials() * 10 < trials; }
};

struct Report {
  std::string ops_unchecked; // why the operation counts were not checked (fxscale cost's error)
  // the target the code was emitted for and its rounding (set by the caller; empty: not said)
  std::string target, target_path, rounding;
  std::vector<KernelReport> kernels;
  bool clean() const;  // nothing above its bound, outside its range, overflowed or violated
};

// One compared value of one call: fixed (the emitted code from the quantised inputs),
// exact (long double from the real inputs), flt (the compiled original, or fxscale's
// interpreter in double without one), interp (fxscale's interpreter in double).
struct Sample {
  // the fixed-point value and the exact reference in long double: a double word has 62 bits,
  // more than a double holds, and their difference is what is judged
  long double fixed = 0, exact = 0;
  double flt = 0, interp = 0;
  // how far the compiled original may stand from the IR read in double, relative to the
  // value's magnitude: libm's last bits; a source in single precision (float) rounds to 24
  // bits at every operation, and over a kernel's operations that reaches 1e-4
  double original_rel = 1e-12;
};
// Counts one sample of value `v` (at `price`) into `kr`: above its error bound, outside its
// static range, the original against the IR, and the worst cases.
void judge(KernelReport &kr, const ranges::ValueRange &v, double price, const Sample &s);

// Emit, build and run. `files` is what emit::emit returned for `a`.
// The verification, or the error that prevents it (a work directory, a build or an inputs
// file that fails): the analyzer's error style, llvm::Expected.
llvm::Expected<Report> run(const Analysed &a, const std::vector<emit::File> &files, const Options &opt);
std::string text(const Report &r);
std::string json(const Report &r);

} // namespace fx::verify

#endif // FX_VERIFY_VERIFY_H
