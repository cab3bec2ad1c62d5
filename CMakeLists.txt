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

# fxscale_add_kernels (cmake/fxscaleFunctions.cmake) with this tree's tool and runtime: the
# same function an installed package gives (find_package(fxscale); examples/).
set(FXSCALE_EXECUTABLE $<TARGET_FILE:fxscale>)
set(FXSCALE_RUNTIME_DIR ${CMAKE_CURRENT_SOURCE_DIR}/runtime)
set(FXSCALE_TOOL_TARGET fxscale)
include(fxscaleFunctions)

add_subdirectory(algorithm)
add_subdirectory(bench)

# The installable package: PREFIX/bin/fxscale, PREFIX/share/fxscale/runtime,
# PREFIX/include/fxscale/fx/annotate.h, PREFIX/lib/cmake/fxscale (find_package(fxscale)).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FXSCALE_INSTALL_RUNTIMEDIR ${CMAKE_INSTALL_DATADIR}/fxscale/runtime)
set(FXSCALE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fxscale)
set(FXSCALE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fxscale)
install(TARGETS fxscale RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES runtime/fx_runtime.h runtime/fx_runtime.c runtime/fx_convert.h runtime/README.md
        DESTINATION ${FXSCALE_INSTALL_RUNTIMEDIR})
install(DIRECTORY runtime/targets DESTINATION ${FXSCALE_INSTALL_RUNTIMEDIR} FILES_MATCHING PATTERN "*.target")
install(DIRECTORY annotations/fx DESTINATION ${FXSCALE_INSTALL_INCLUDEDIR})
configure_package_config_file(cmake/fxscaleConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/fxscaleConfig.cmake
  INSTALL_DESTINATION ${FXSCALE_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR FXSCALE_INSTALL_RUNTIMEDIR FXSCALE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fxscaleConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fxscaleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fxscaleConfigVersion.cmake
        cmake/fxscaleFunctions.cmake DESTINATION ${FXSCALE_INSTALL_CMAKEDIR})

enable_testing()
add_subdirectory(tests)
