# algorithm/fixed: the VS algorithm in fixed point, as the simulation and the benches run it.
# Its code is emitted by fxscale at build time (split estimator, target malachite3, the
# accepted prices of algorithm/vs/baseline-split.json kept) and compiled in checked mode,
# through fxscale_add_kernels, the function find_package(fxscale) gives; vs_fixed drives it
# with physical values (vs_fixed.h).
set(VS_UNROLL 16 CACHE INTERNAL "fxscale emit --unroll of the shipped VS code")
set(VS_SRC ${PROJECT_SOURCE_DIR}/algorithm/vs)
set(VS_EMIT_DIR ${CMAKE_CURRENT_BINARY_DIR}/vs_emitted CACHE INTERNAL "the emitted VS C")
fxscale_add_kernels(vs_emitted
  SOURCES algorithm/vs/vs_blocks.cpp algorithm/vs/vs_dense.cpp algorithm/vs/vs_split.cpp
  KERNELS "split|block0|block4[13]"
  TARGET_DESC malachite3
  BASELINE algorithm/vs/baseline-split.json
  BASE_DIR ${PROJECT_SOURCE_DIR}
  OUT ${VS_EMIT_DIR}
  FLAGS -std=c++17 -Ialgorithm/vs
  # the 4-element loops of the split estimator unrolled: per-element prices become constant
  # shifts and the loops' own counting goes (reports/table3.md has both forms)
  EMIT_OPTIONS --unroll=${VS_UNROLL}
  DEPENDS ${VS_SRC}/vs.h ${VS_SRC}/vs_config.h
  CHECKED)
target_compile_options(vs_emitted PRIVATE -Wall -Wextra -Werror -pedantic)
set(VS_EMITTED ${vs_emitted_FX_C_SOURCES} CACHE INTERNAL "the emitted VS C files")

add_library(vs_fixed STATIC vs_fixed.cpp)
target_link_libraries(vs_fixed PUBLIC vs_sim vs_emitted)
target_include_directories(vs_fixed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vs_fixed PRIVATE ${PROJECT_SOURCE_DIR}/analyzer) # emit/Sites.h (header-only)

# The dense (paper-faithful) estimator in fixed point: its own emitted code (the dense kernels
# with the blocks they share, priced for this estimator alone, loops kept: its 16 x 16 updates
# unrolled would be some 10^4 statements), driven by the same vs_fixed.cpp (VS_FIXED_DENSE).
# No accepted baseline: nothing else consumes its prices. Its emitted blocks have the split
# build's names, so a program links one of the two (bench/vs-dense-fixed links this one).
set(VS_EMIT_DENSE_DIR ${CMAKE_CURRENT_BINARY_DIR}/vs_emitted_dense CACHE INTERNAL "the emitted dense VS C")
fxscale_add_kernels(vs_emitted_dense
  SOURCES algorithm/vs/vs_blocks.cpp algorithm/vs/vs_dense.cpp algorithm/vs/vs_split.cpp
  KERNELS "dense|block0|block4[13]"
  TARGET_DESC malachite3
  BASE_DIR ${PROJECT_SOURCE_DIR}
  OUT ${VS_EMIT_DENSE_DIR}
  FLAGS -std=c++17 -Ialgorithm/vs
  DEPENDS ${VS_SRC}/vs.h ${VS_SRC}/vs_config.h
  CHECKED)
target_compile_options(vs_emitted_dense PRIVATE -Wall -Wextra -Werror -pedantic)

add_library(vs_fixed_dense STATIC vs_fixed.cpp)
target_compile_definitions(vs_fixed_dense PRIVATE VS_FIXED_DENSE=1)
target_link_libraries(vs_fixed_dense PUBLIC vs_sim vs_emitted_dense)
target_include_directories(vs_fixed_dense PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vs_fixed_dense PRIVATE ${PROJECT_SOURCE_DIR}/analyzer)
