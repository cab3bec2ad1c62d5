// Target.h: target descriptions (runtime/targets/*.target; format in runtime/README.md).
//
// A target file is `key: value` lines; `#` starts a comment line. read_target takes a name
// (runtime/targets/NAME.target) or a path (anything with a '/' or ending in .target). Every
// key must be known and every value valid; a missing required key, an unknown or repeated
// key, or a bad value is an error naming FILE:LINE:COL, so a typo in a cost table is never
// silently a default.
#ifndef FX_DRIVER_TARGET_H
#define FX_DRIVER_TARGET_H

#include <map>
#include <string>

namespace fx::driver {

struct Target {
  std::string path; // the file it was read from
  std::string name;
  int word_bits = 32, product_bits = 64;
  bool truncate = false;      // rounding: truncate (floor) instead of nearest
  bool arithmetic_shift = true;
  double clock_hz = 0;        // 0: not given
  // Cycles per operation kind (cost_add, cost_mul, ...), by kind without the prefix.
  std::map<std::string, double> cycles;
};

// The cost keys a target may give (cost_<kind>), in the order the format documents them.
extern const char *const kCostKinds[];

bool read_target(const std::string &name_or_path, const std::string &runtime_dir, Target &t, std::string &error);
// False (and why) when the emitted C file `path` was written for a target of the other
// rounding than t's: it calls other runtime routines, so t's cycles would be another
// program's. Each emitted unit names its rounding at the line of its rounding symbol; a
// file without that line (not fxscale's) passes.
bool emitted_for(const std::string &path, const Target &t, std::string &error);

} // namespace fx::driver

#endif
