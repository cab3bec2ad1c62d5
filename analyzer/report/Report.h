// Report.h: rendering of the analysis: clang-style text (through Clang's
// DiagnosticsEngine, so carets and notes look like a compiler's), JSON (the contract of
// architecture.md), SARIF 2.1.0 and a Markdown price table. All formats render the same
// records; values are listed sorted by name so that two runs diff cleanly.
#ifndef FX_REPORT_REPORT_H
#define FX_REPORT_REPORT_H

#include "ir/Diag.h"
#include "range/Analysis.h"
#include "scale/Scale.h"
#include "scale/Scale.h"

#include <string>

namespace llvm {
class raw_ostream;
}

namespace fx::report {

struct Input {
  const ir::Module &m;
  const ranges::Result &r;
  const scale::Plan &plan;
  const DiagList &diags;
  scale::Rounding rounding = scale::Rounding::Nearest;
  std::vector<std::string> inputs; // the analysed files, as given
};

void text(const Input &in, llvm::raw_ostream &os, bool color);
std::string json(const Input &in);
std::string sarif(const Input &in);
std::string table(const Input &in);

// "1.5e-07" style shortest round-trip rendering used in every format.
std::string num(double v);
// Which method gave an error bound: "exact" (0), "taylor" (the first-order Taylor form,
// roundoff/Form.h) or "interval" (the interval propagation, roundoff/Transfer.h).
const char *error_method(double err, bool taylor);
// A struct field the kernels store into, priced for the hull of those stores where its
// annotation is wider (state refinement) and its word cannot hold every value of the
// annotation at that price: a host that sets it must stay inside that hull.
// Text reports name them in one closing note, JSON gives each its `annotated_range`.
bool priced_narrower(const Input &in, int key);

} // namespace fx::report

#endif // FX_REPORT_REPORT_H
