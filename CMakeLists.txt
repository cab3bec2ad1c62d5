# fxscale: automatic fixed-point scaling (price selection) for annotated float C++.
cmake_minimum_required(VERSION 3.20)
# C is enabled because ClangConfig.cmake needs it.
project(fxscale VERSION 0.16.0 LANGUAGES C CXX)
# The tool's version (fxscale --version; carried in JSON and SARIF; a baseline records it).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON) # so `fxscale analyze -p build` reads the repo's sources
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Dependencies)

add_compile_options(-Wall -Wextra)

# annotations: header-only, the contract every annotated source includes.
add_library(fx_annotations INTERFACE)
target_include_directories(fx_annotations INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/annotations)

add_subdirectory(runtime)
add_subdirectory(analyzer)
add_subdirectory(algorithm)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
