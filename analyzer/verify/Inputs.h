// Inputs.h: verify --inputs, the file of given calls (Inputs.cpp).
#ifndef FX_VERIFY_INPUTS_H
#define FX_VERIFY_INPUTS_H

#include "verify/Verify.h"

#include <map>
#include <string>
#include <vector>

namespace fx::verify {

// The inputs file: a header `kernel,NAME,NAME,...` (NAME as in the JSON report: `k::x`,
// `Filt::y`, `VsInput::dgamma[3][1]`), then one call per line: the kernel's name and the
// values (physical units; an empty field is drawn inside its range). `#` starts a comment.
// Into `given`: per kernel, its rows (analysis key -> value); false and `error` (at its
// line) on a file that breaks any of that.
bool read_inputs(const Analysed &a, const std::vector<const ir::Function *> &kernels, const std::string &file,
                 std::map<std::string, std::vector<std::map<int, double>>> &given, std::string &error);

} // namespace fx::verify

#endif
