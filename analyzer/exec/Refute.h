// Refute.h: a search for inputs that break an annotation the analysis could not prove.
//
// An FX_RANGE on a stored value (a local, a field, a result) is a claim about every input
// inside the kernels' annotated ranges. When the range stage cannot prove it, this search
// runs the kernels in long double (exec, Mode::Exact) from points of that input box: the
// all-low and all-high corners, each single input flipped, then random corners and
// interior points. A point whose stored value leaves the annotation by more than rounding
// noise is a witness: the annotation is refuted, not merely unproven.
#ifndef FX_EXEC_REFUTE_H
#define FX_EXEC_REFUTE_H

#include "exec/Exec.h"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fx::exec {

struct Witness {
  bool found = false;
  std::string kernel;
  std::vector<std::pair<std::string, double>> inputs; // value name (as in the JSON) -> value
  int key = -1;     // the value that left its annotation
  int call = 0;      // the search's call that found it (earlier: a simpler pattern)
  double value = 0; // what it held
  std::string pattern; // the inputs in words, when they follow one ("every input at ...")
};

// A value and a side of its annotation (true: above its high end, false: below its low end).
using Side = std::pair<int, bool>;

// How far past its annotation a value must be to leave it, beyond what rounding explains
// (the long double run's, the analysis' outward rounding): 1e-9 of the annotation's scale;
// 0 for an integer, whose arithmetic is exact (INT_MAX + 1 above [0, INT_MAX] leaves it).
double outside_tolerance(const ir::Annot &a, bool integer);

// Searches every kernel for inputs that store into a value of `wanted` one outside its
// FX_RANGE on that side, in at most `max_calls` calls per kernel and `max_ops` interpreted
// operations in all (a count, not a time: the same input gives the same findings on any
// machine), each kernel an equal share of what is left when its turn comes; the first witness
// found for each. Sides are searched apart, so that a store that can only leave the
// annotation above is never shown a witness of another store's leaving it below.
std::map<Side, Witness> refute(const ir::Module &m, const ranges::Result &r, const std::set<Side> &wanted,
                               int max_calls = 600, unsigned long long max_ops = 10000000);

} // namespace fx::exec

#endif
