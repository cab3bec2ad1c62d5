// Paths.cpp: see Paths.h.
#include "driver/Paths.h"

#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

namespace fx::driver {
namespace {
// PREFIX/<rel> when this executable is PREFIX/bin/fxscale and that directory holds `probe`.
std::string installed(const char *rel, const char *probe) {
  static int anchor;
  const std::string exe = llvm::sys::fs::getMainExecutable(nullptr, &anchor);
  if (exe.empty())
    return {};
  llvm::SmallString<256> p(llvm::sys::path::parent_path(llvm::sys::path::parent_path(exe)));
  llvm::sys::path::append(p, rel);
  llvm::SmallString<256> f(p);
  llvm::sys::path::append(f, probe);
  return llvm::sys::fs::exists(f) ? std::string(p) : std::string();
}
} // namespace

std::string runtime_dir() {
  static const std::string d = [] {
    const std::string i = installed("share/fxscale/runtime", "fx_runtime.h");
    return i.empty() ? std::string(FX_RUNTIME_DIR) : i;
  }();
  return d;
}

std::string annotations_dir() {
  static const std::string d = [] {
    const std::string i = installed("include/fxscale", "fx/annotate.h");
    return i.empty() ? std::string(FX_ANNOTATIONS_DIR) : i;
  }();
  return d;
}

} // namespace fx::driver
