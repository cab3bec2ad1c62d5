// Analysis.h: the range stage's interface: sound ranges for every value of every kernel (and,
// given the roundoff stage's error transfer, the walk that bounds their errors).
//
// The analysis is an abstract interpretation of the IR that unrolls every constant-trip
// loop and inlines every call, so array indices are concrete and each array element has
// its own range. Values are pairs (interval, affine form); a branch whose condition is
// undecided runs both arms (each with the condition's refinement) and joins them.
//
// Entry state: every cell of a kernel's reference parameters (and its by-value parameters)
// starts from its FX_RANGE annotation. Every store to an annotated cell is checked against
// the annotation; when intervals and affine forms cannot prove it, Z3 is asked; if that
// fails too the value is clamped to the annotation, the cell's key is marked assumed and
// fx-unproven-range is reported at the store. After a first pass, state that every kernel
// provably keeps inside a tighter hull S of its stores is re-analysed from S: by
// monotonicity of the abstract semantics, F(S) ⊆ F(annotation) = S, so S is an inductive
// invariant of any sequence of kernel calls (assuming the state changes only through the
// analysed kernels; architecture.md "Sound or say so").
//
// Values are aggregated by key: a struct field element (`VsState::W[2]`), a local or
// parameter element (`kernel::var[i]`), a global table element; and by IR expression.
#ifndef FX_RANGE_ANALYSIS_H
#define FX_RANGE_ANALYSIS_H

#include "ir/Diag.h"
#include "ir/IR.h"
#include "range/Interval.h"
#include "range/Sym.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace fx::ranges {


struct ValueRange {
  int value = -1;          // its identity (ir::Values)
  std::string name;
  const ir::Annot *annot = nullptr;
  ir::Scalar scalar = ir::Scalar::Real;
  ir::SrcLoc decl_loc;
  Interval range;          // hull of every value the key holds (entry values included)
  bool seen = false;       // read or written by some kernel
  bool written = false;
  bool assumed = false;    // its range rests on an assumption (see origin_reason)
  std::string origin_reason;
  bool global = false;     // a constant table
  double err = 0;          // roundoff pass: bound of |fixed - exact| over all its values
  bool taylor = false;     // roundoff pass: that bound is a Taylor form's (roundoff/Form.h)
  int boxes = 1;           // roundoff pass: the largest over this many input boxes (roundoff::settle)
  Interval fixed;          // roundoff pass: hull of the fixed-point values it holds
  bool has_fixed = false;
};

struct ExprRange {
  Interval range;
  bool seen = false;
  bool assumed = false;
  double err = 0;
  bool taylor = false;   // roundoff pass: err is a Taylor form's bound (roundoff/Form.h)
  int boxes = 1;         // roundoff pass: the largest over this many input boxes
  Interval fixed;        // roundoff pass: hull of its fixed-point values
  bool has_fixed = false;
  // roundoff pass: its values where it runs inside an arm of a branch the fixed-point code may
  // decide otherwise (both arms run, each refined by its condition relaxed by the error
  // bounds: Flips.cpp)
  Interval flip_range;
  bool has_flip = false;
  std::vector<int> keys; // Load: the keys it reads
};

struct Options {
  ProverLimits z3; // per query and per run; resource counts, so results do not depend on time
  bool use_z3 = true;
  bool refine_state = true;
  // a / b of correlated affine forms by its linear-fractional range (Affine::quotient_range);
  // off: the quotient of the ranges, as before (fx-bench measures the two side by side)
  bool linear_fractional = true;
};

struct Stats {
  unsigned z3_queries = 0, z3_proved = 0, z3_cached = 0, z3_skipped = 0;
  unsigned long long z3_rlimit = 0;
  double z3_ms = 0;
  unsigned long long ops = 0; // abstract operations evaluated (last pass)
};

struct Result {
  std::vector<ValueRange> values;
  std::vector<int> key_of_value; // ir::Values id -> key (-1: no analysed kernel reaches it)
  int key(int value) const {
    return value >= 0 && value < static_cast<int>(key_of_value.size()) ? key_of_value[value] : -1;
  }
  std::vector<ExprRange> exprs;                      // by expr id
  std::map<std::pair<int, int>, Interval> stores;    // (stmt id, key) -> stored hull
  std::map<int, ir::SrcLoc> store_locs;              // stmt id -> its location
  // (stmt id, key) -> the values a store the reported pass could not keep inside the key's
  // annotation holds there, before the annotation is assumed (exec::refute's sides)
  std::map<std::pair<int, int>, Interval> unproven_stored;
  Stats stats;
  std::map<int, Interval> refined_entry; // pass-2 entry ranges (for the roundoff pass)
  std::set<int> unproven_entry;
};

// Ranges (pass 1, and pass 2 from refined state). Findings go to diags.
Result analyze(const ir::Module &m, const Options &opt, DiagList &diags);

// What each assignment's value expression stores: the hull of its statement's stores (by
// value expr id), and whether a destination's range rests on an assumption. Where a store
// narrows the value (to its variable's annotation), the hull is narrower than the
// expression's own range (analyze narrows that range to it; scale::choose its fixed hull).
struct Stored {
  Interval hull;
  bool assumed = false;
};
std::map<int, Stored> stored_by_value(const ir::Module &m, const Result &r);
class ErrorTransfer;
// The final pass again, with the roundoff stage's error transfer (range/ErrorTransfer.h):
// fills r's error bounds and fixed-point hulls (err, fixed). The fx-domain findings of
// fixed-point operands that leave an operation's domain where the exact ones do not (a log
// whose fixed argument can be 0) go to diags. False when the pass could not finish (a kernel
// beyond the analysis' limits, PassState::fatal): r's bounds are then incomplete.
bool with_errors(const ir::Module &m, const Options &opt, const ErrorTransfer &t, Result &r, DiagList &diags);

} // namespace fx::ranges

#endif // FX_RANGE_ANALYSIS_H
