// support.cpp: see support.h. The snippet goes through the same pipeline as fxscale
// analyze (driver::analyse: frontend, range, the scale and roundoff fixpoint, check), from a
// file written under the test's working directory (inside the build tree).
#include "support.h"

#include "driver/Pipeline.h"

#include <atomic>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace fxtest {

std::unique_ptr<Analysed> analyse(const std::string &code, fx::ranges::Rounding rounding, bool use_z3) {
  static std::atomic<int> counter{0};
  auto a = std::make_unique<Analysed>();
  ::mkdir("unit-src", 0755);
  const std::string path =
      "unit-src/snippet" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".cpp";
  std::ofstream(path) << "#include \"fx/annotate.h\"\n#include <cmath>\n" << code;
  fx::driver::Config cfg;
  cfg.rounding = rounding;
  cfg.check.rounding = rounding;
  cfg.range.use_z3 = use_z3;
  auto r = fx::driver::analyse({path}, {"-std=c++17"}, cfg);
  ::unlink(path.c_str());
  a->m = std::move(r->m);
  a->diags = std::move(r->diags);
  a->r = std::move(r->r);
  a->plan = std::move(r->plan);
  a->pricing = std::move(r->pricing);
  // ok: the whole pipeline ran and found nothing at error level (a test that wants the
  // findings of a failing analysis reads diags).
  a->ok = r->status == fx::driver::Status::Ok && !a->diags.has_errors();
  return a;
}

} // namespace fxtest
