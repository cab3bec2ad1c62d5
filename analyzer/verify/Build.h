// Build.h: the compiled pieces verify runs (internal to verify/): the emitted code as a
// shared object (checked mode or UBSan), and the float original compiled from the user's
// own sources with an entry per kernel (and per FX_DRAW function).
#ifndef FX_VERIFY_BUILD_H
#define FX_VERIFY_BUILD_H

#include "verify/Verify.h"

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

} // namespace fx::verify

#endif // FX_VERIFY_BUILD_H
