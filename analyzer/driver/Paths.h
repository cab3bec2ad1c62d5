// Paths.h: where fxscale finds its runtime (fx_runtime.h/.c, targets/) and the annotation
// header (fx/annotate.h). An installed fxscale (`cmake --install`: PREFIX/bin/fxscale) uses
// PREFIX/share/fxscale/runtime and PREFIX/include/fxscale; a build-tree fxscale the source
// tree's runtime/ and annotations/.
#ifndef FX_DRIVER_PATHS_H
#define FX_DRIVER_PATHS_H

#include <string>

namespace fx::driver {

std::string runtime_dir();
std::string annotations_dir();

} // namespace fx::driver

#endif
