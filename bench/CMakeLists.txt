# bench: programs that measure fxscale on the VS algorithm and write reports/.
set(VS_UNROLL 16) # fxscale emit --unroll of the shipped VS code; the benches emit it the same way
add_library(vs_fx STATIC vs_fx.cpp)
target_link_libraries(vs_fx PUBLIC vs_sim fx_pipeline fx_exec)
target_include_directories(vs_fx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vs_fx PUBLIC FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_VS_UNROLL=${VS_UNROLL})


add_executable(vs-analysis vs_analysis_main.cpp)
target_link_libraries(vs-analysis PRIVATE vs_fx fx_report)

add_executable(vs-ranges vs_ranges_main.cpp box_search.cpp)
target_link_libraries(vs-ranges PRIVATE vs_fx fx_verify)

add_executable(fx-bench fx_bench_main.cpp)
target_link_libraries(fx-bench PRIVATE fx_pipeline fx_exec)
target_compile_definitions(fx-bench PRIVATE FXSCALE_BIN="$<TARGET_FILE:fxscale>"
  FX_CLANGXX="${FX_CLANGXX}" FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(fx-bench fxscale)

# The VS algorithm's fixed-point code, emitted by fxscale at build time (split estimator,
# target malachite3, the accepted prices of algorithm/vs/baseline-split.json kept), compiled
# in checked mode: through fxscale_add_kernels, the function find_package(fxscale) gives.
set(VS_SRC ${PROJECT_SOURCE_DIR}/algorithm/vs)
set(VS_EMIT_DIR ${CMAKE_CURRENT_BINARY_DIR}/vs_emitted)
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
set(VS_EMITTED ${vs_emitted_FX_C_SOURCES})

add_library(vs_fixed STATIC vs_fixed.cpp)
target_link_libraries(vs_fixed PUBLIC vs_sim vs_emitted)
target_include_directories(vs_fixed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(vs-verify vs_verify_main.cpp)
target_link_libraries(vs-verify PRIVATE vs_fx vs_fixed fx_verify)
target_compile_definitions(vs-verify PRIVATE FX_VS_EMIT_DIR="${VS_EMIT_DIR}"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")

# The same emitted code under UBSan (a test runs it over every case).
add_library(vs_emitted_ubsan STATIC ${VS_EMITTED} ${PROJECT_SOURCE_DIR}/runtime/fx_runtime.c)
target_include_directories(vs_emitted_ubsan PUBLIC ${VS_EMIT_DIR} ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(vs_emitted_ubsan PUBLIC FX_CHECKED=1)
target_compile_options(vs_emitted_ubsan PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic
                       -fsanitize=undefined -fno-sanitize-recover=all)
add_executable(vs-ubsan vs_ubsan_main.cpp vs_fixed.cpp)
target_link_libraries(vs-ubsan PRIVATE vs_sim vs_emitted_ubsan)
target_include_directories(vs-ubsan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vs-ubsan PRIVATE -fsanitize=undefined -fno-sanitize-recover=all)
target_link_options(vs-ubsan PRIVATE -fsanitize=undefined)

# The same emitted code counting its runtime calls (FX_COUNT_OPS), and the machine-time
# report in the form of the paper's Table 3 with the calibration of the cycle table.
add_library(vs_emitted_count STATIC ${VS_EMITTED})
target_include_directories(vs_emitted_count PUBLIC ${VS_EMIT_DIR})
target_compile_definitions(vs_emitted_count PRIVATE FX_COUNT_OPS=1)
target_compile_options(vs_emitted_count PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
target_link_libraries(vs_emitted_count PUBLIC fx_runtime_nearest)
add_executable(vs-table3 vs_table3_main.cpp vs_fixed.cpp)
target_link_libraries(vs-table3 PRIVATE vs_fx vs_emitted_count fx_cost fx_emit)
target_compile_definitions(vs-table3 PRIVATE FX_VS_EMIT_DIR="${VS_EMIT_DIR}"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")

# The measured inputs of the VS algorithm's HTML report (observed ranges, fixed against float
# over a flight); `fxscale report` writes reports/vs-report.html from them (scripts/fx main).
add_executable(vs-report-data vs_report_main.cpp)
target_link_libraries(vs-report-data PRIVATE vs_fx vs_fixed)
