// box_search.h: how far each value can really go, given only what the analysis is told.
//
// fxscale's static range of a value covers every call of every kernel from inputs and state
// anywhere inside the ranges the analysis starts them from (annotations; the refined entry
// of state). A flight shows only part of that box, so a static range can be loose against a
// flight for two reasons: the annotated envelope is wider than the flight, or the analysis
// over-approximates. This search separates them: it runs each kernel in fxscale's reference
// interpreter (float) from points of the box and looks for the largest magnitude of every
// value: first from seeds (states a flight held) and random points (each input at an end of
// its range, at 0, or uniform), then, for each value still loose, from the best point found
// for it, by coordinate ascent over the inputs that move it, joint moves of related array
// cells (common shift, scaling to a bound, sign flip) and random hill climbing. A call
// that violates an fx::range assumption is discarded: the analysis' ranges after that
// statement hold only where it is true. Every point found is a witness: a real input the
// static range must cover, so log2(static max / found max) bounds the analysis' own slack
// from above.
#ifndef FX_BENCH_BOX_SEARCH_H
#define FX_BENCH_BOX_SEARCH_H

#include "driver/Pipeline.h"

#include <map>
#include <string>
#include <vector>

namespace boxsearch {

// A point to start from: values of whole objects, per struct name, in the order of
// fx::verify::cells_of (for example the state a flight held on entry to a step). A kernel
// whose fx::range assumptions random points violate is searched around such points.
struct Seed {
  std::map<std::string, std::vector<double>> cells;
};

struct Options {
  long random_points = 3000;    // per kernel
  int climb_steps = 120;        // per loose value and kernel
  double loose_bits = 0.1;      // climb for values whose slack is above this
  long max_calls = 60000;       // per kernel, both phases
  unsigned seed = 1;
  // Known witnesses (a flight's maxima, per key; empty: none): values already this close to
  // their static max need no climb.
  std::vector<double> known;
  std::vector<Seed> seeds; // evaluated first, in every kernel taking one of their structs
};

struct KernelStats {
  std::string name;
  std::string skipped; // why the kernel was not searched
  long calls = 0, rejected = 0, errors = 0;
  long seeded = 0; // calls from seeds
};

struct Result {
  std::vector<double> max_mag; // per analysis key: the largest |value| found (0: none)
  std::vector<bool> seen;
  std::vector<KernelStats> kernels;
  double seconds = 0;
};

Result search(const fx::driver::Analysis &a, const Options &o);

} // namespace boxsearch

#endif
