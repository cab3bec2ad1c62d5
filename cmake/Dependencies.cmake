# Dependencies.cmake: find every dependency as a Debian package provides it; a missing one
# stops configure with the name of the package to install (scripts/deps installs them all).

include(FindPkgConfig)

macro(fx_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "fxscale: ${what} not found. Install the Debian package '${package}' "
                        "(or run scripts/deps, which installs everything the build needs).")
  endif()
endmacro()

# LLVM / Clang 14 (libTooling). ClangConfig.cmake reports no version: none is passed.
find_package(LLVM 14 CONFIG QUIET HINTS /usr/lib/llvm-14/lib/cmake/llvm)
fx_require(LLVM_FOUND "LLVM 14 (LLVMConfig.cmake)" "llvm-14-dev")
find_package(Clang CONFIG QUIET HINTS /usr/lib/llvm-14/lib/cmake/clang)
if(Clang_FOUND AND NOT EXISTS "${CLANG_INCLUDE_DIRS}/clang/Tooling/Tooling.h")
  # ClangConfig.cmake ships in libclang-common-14-dev; the headers in libclang-14-dev.
  set(Clang_FOUND FALSE)
endif()
fx_require(Clang_FOUND "Clang 14 libTooling headers" "libclang-14-dev")
set(FX_CLANG_RESOURCE_DIR "${LLVM_LIBRARY_DIR}/clang/${LLVM_PACKAGE_VERSION}")
if(NOT EXISTS "${FX_CLANG_RESOURCE_DIR}/include/stddef.h")
  message(FATAL_ERROR "fxscale: Clang's resource directory (${FX_CLANG_RESOURCE_DIR}) has no "
                      "headers. Install the Debian package 'libclang-common-14-dev'.")
endif()
separate_arguments(LLVM_DEFINITIONS_LIST NATIVE_COMMAND ${LLVM_DEFINITIONS})
find_program(FX_CLANGXX clang++-14 HINTS ${LLVM_TOOLS_BINARY_DIR})
fx_require(FX_CLANGXX "clang++-14" "clang-14")

# lit and FileCheck (llvm-14-tools).
find_program(FX_FILECHECK FileCheck HINTS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
fx_require(FX_FILECHECK "FileCheck" "llvm-14-tools")
find_program(FX_SPLIT_FILE split-file HINTS ${LLVM_TOOLS_BINARY_DIR} NO_DEFAULT_PATH)
fx_require(FX_SPLIT_FILE "split-file" "llvm-14-tools")
find_file(FX_LIT lit.py HINTS /usr/lib/llvm-14/build/utils/lit NO_DEFAULT_PATH)
fx_require(FX_LIT "lit" "llvm-14-tools")

# Z3: Debian's package has no CMake config; pkg-config z3.
pkg_check_modules(Z3 QUIET IMPORTED_TARGET z3)
fx_require(Z3_FOUND "Z3 (pkg-config z3)" "libz3-dev")

# Eigen 3.4.
find_package(Eigen3 3.4 CONFIG QUIET)
fx_require(Eigen3_FOUND "Eigen 3.4 (Eigen3Config.cmake)" "libeigen3-dev")

# GoogleTest.
find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  find_package(GTest QUIET)
endif()
fx_require(GTest_FOUND "GoogleTest" "libgtest-dev")

find_package(Python3 COMPONENTS Interpreter QUIET)
fx_require(Python3_FOUND "Python 3 (for lit)" "python3")
find_package(Threads REQUIRED)
