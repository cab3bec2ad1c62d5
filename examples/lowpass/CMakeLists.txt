# An example project using an installed fxscale: the float source is analysed and emitted as
# scaled integer C at build time, and re-emitted whenever it changes.
#   cmake -S examples/lowpass -B build-lowpass -G Ninja -DCMAKE_PREFIX_PATH=<fxscale prefix>
#   cmake --build build-lowpass && build-lowpass/lowpass
cmake_minimum_required(VERSION 3.20)
project(lowpass_example C CXX)

find_package(fxscale 0.16 REQUIRED)

# lowpass_fx: a static library of the emitted C (lowpass_fx.c, fx_types.c, the runtime),
# keeping the prices accepted in accepted.json where they still fit.
fxscale_add_kernels(lowpass_fx
  SOURCES lowpass.cpp
  BASELINE accepted.json
  FLAGS -std=c++17)

# The float original, for the comparison in main.cpp.
add_library(lowpass_float STATIC float_original.cpp)
target_link_libraries(lowpass_float PRIVATE fxscale::annotations)
target_compile_features(lowpass_float PRIVATE cxx_std_17)

add_executable(lowpass main.cpp)
target_link_libraries(lowpass PRIVATE lowpass_fx lowpass_float)

# The same library from plain C99 (the header's interface; the library brings libm along).
add_executable(step_response step_response.c)
target_link_libraries(step_response PRIVATE lowpass_fx)
