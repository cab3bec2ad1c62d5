// Build.h: the compiled pieces verify runs (internal to verify/): the emitted code as a
// shared object (checked mode or UBSan), and the float original compiled from the user's
// own sources with an entry per kernel (and per FX_DRAW function).
#ifndef FX_VERIFY_BUILD_H
#define FX_VERIFY_BUILD_H

#include "verify/Verify.h"

#include <map>
#include <string>
#include <vector>

namespace fx::verify {

// `s` quoted for /bin/sh.
std::string quote(const std::string &s);

// The float original as the shared object `so` (in `dir`): per kernel K
//   extern "C" double fxr_K(double *const *refs, const double *vals)
// which builds K's arguments from the cells (in the IR's cell order, as the emitted structs
// keep them), calls it and writes the reference arguments back; per FX_DRAW function of K
//   extern "C" void fxd_K(double *const *refs, double *vals)
// which passes the arguments through it and writes all of them back.
bool build_reference(const Analysed &a, const Options &opt, const std::string &dir, std::string &so,
                     std::string &error);

// The emitted code as the shared object `so`: the checked mode (overflow counters), or with
// UBSan trapping on the first undefined behaviour.
bool build_emitted(const Options &opt, const std::string &dir, const std::vector<std::string> &sources, bool truncate,
                   bool ubsan, const std::string &so, std::string &error);

// fxv_wrap.c: per kernel K that `skipped` does not name, an entry with one signature,
//   int64_t fxv_K(void *const *refs, const int64_t *vals)
// calling the emitted K with its reference arguments from refs and the others from vals;
// per struct S of `layouts` (a struct's cell paths, in CellMap's order), the emitted struct's
// layout as the compiler lays it out, which verify fills and reads cells by:
//   const size_t fxv_layout_S[] = {sizeof(struct S), offsetof(struct S, path_0), ...}
std::string wrapper_source(const std::vector<const ir::Function *> &kernels,
                           const std::map<const ir::Function *, std::string> &skipped,
                           const std::vector<std::string> &headers,
                           const std::map<std::string, std::vector<std::string>> &layouts);

// The built code, loaded: the emitted code in checked mode with its runtime's counters
// (overflows, fx::range violations, the sites of the first of each since they were last 0,
// calls per runtime function), and the float original when one was built.
struct Loaded {
  void *fixed = nullptr, *ref = nullptr;
  long *overflow_count = nullptr, *assume_count = nullptr;
  const char **first_ov_file = nullptr, **first_as_file = nullptr;
  int *first_ov_line = nullptr, *first_as_line = nullptr;
  unsigned long long *op_calls = nullptr;
  const char *const *op_names = nullptr;
  int n_ops = 0;
  Loaded() = default;
  Loaded(const Loaded &) = delete;
  Loaded &operator=(const Loaded &) = delete;
  ~Loaded();
};
bool load(const std::string &fixed_so, const std::string &ref_so, Loaded &l, std::string &error);

} // namespace fx::verify

#endif // FX_VERIFY_BUILD_H
