// Pipeline.h: the whole analysis as one call, for the driver and for programs that build
// on its results (the VS benchmarks, the verification harness).
//
// parse (Clang, through a compilation database) -> frontend (or an IR file through
// ir/Parser) -> range -> roundoff (scale's
// prices and the error bounds, to their fixpoint) -> check. Status: Ok; InputError (the
// input does not parse, uses constructs outside the subset, has malformed annotations, or
// no kernel): diags say why and later stages did not run.
#ifndef FX_DRIVER_PIPELINE_H
#define FX_DRIVER_PIPELINE_H

#include "check/Check.h"
#include "ir/Diag.h"
#include "ir/IR.h"
#include "range/Analysis.h"
#include "scale/Scale.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace clang::tooling {
class CompilationDatabase;
}

namespace fx::driver {

struct Config {
  ranges::Options range;
  check::Options check;
  scale::Rounding rounding = scale::Rounding::Nearest;
  int word_bits = 32;
  std::string kernels; // regex of entry points ("" = all)
  scale::Locks locks;  // analyze --lock: accepted prices kept where they still fit
  bool taylor = true;  // error bounds by Taylor forms too (roundoff::Config::taylor)
  int boxes = 64;      // and on sub-boxes of the inputs (roundoff::Config::boxes)
  bool taylor_only = false; // roundoff::Config::taylor_only (tests)
  bool one_sided = true;    // roundoff::Config::one_sided (fx-bench: off, the two-sided floors before it)
  // Called as each stage starts ("ranges", "prices", ...): progress for long runs.
  std::function<void(const std::string &)> progress;
};

enum class Status { Ok, ParseError, InputError, NoKernel };

struct Analysis {
  std::unique_ptr<ir::Module> m = std::make_unique<ir::Module>();
  DiagList diags;
  ranges::Result r;
  scale::Plan plan;
  scale::Pricing pricing;
  Status status = Status::Ok;
  std::string error; // for ParseError / NoKernel / a bad --kernels
  // every file the parse read (the sources, the headers they include): never an output
  std::vector<std::string> read;
};

// Analyse `files`. Clang's own diagnostics (parse errors) go to stderr.
std::unique_ptr<Analysis> analyse(const clang::tooling::CompilationDatabase &db,
                                  const std::vector<std::string> &files, const Config &cfg,
                                  bool stop_after_frontend = false);
// Analyse an IR file (the located form of `--dump-ir=located`, or one written by hand:
// ir/Parser.h) instead of C++ sources: the parser in place of Clang and the frontend, then
// the same stages. A file that does not parse: its error on stderr, Status::ParseError.
std::unique_ptr<Analysis> analyse_ir(const std::string &path, const Config &cfg, bool stop_after_frontend = false);
// Convenience: the same with fixed compile flags (e.g. {"-std=c++17", "-Ialgorithm/vs"}).
std::unique_ptr<Analysis> analyse(const std::vector<std::string> &files,
                                  const std::vector<std::string> &flags, const Config &cfg);

} // namespace fx::driver

#endif
