// exec_run.h: the benchmarks' way to run the reference interpreter. A call that cannot run
// (exec::Machine::call's error) ends the program with the interpreter's message and exit 1:
// a benchmark has no partial figures to report.
#ifndef FX_BENCH_EXEC_RUN_H
#define FX_BENCH_EXEC_RUN_H

#include "llvm/Support/Error.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace fxbench {

inline double must(llvm::Expected<double> r, const std::string &what) {
  if (!r) {
    std::fprintf(stderr, "the reference interpreter cannot run %s: %s\n", what.c_str(),
                 llvm::toString(r.takeError()).c_str());
    std::exit(1);
  }
  return *r;
}

} // namespace fxbench

#endif // FX_BENCH_EXEC_RUN_H
