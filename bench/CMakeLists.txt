# bench: programs that measure fxscale on the VS algorithm and write reports/.
# The VS fixed-point build (algorithm/fixed/) gives VS_EMIT_DIR, VS_EMITTED (the emitted C)
# and VS_UNROLL (its emit --unroll), which the benches build and emit the same way.
set(VS_FIXED_DIR ${PROJECT_SOURCE_DIR}/algorithm/fixed)
add_library(vs_fx STATIC vs_fx.cpp)
target_link_libraries(vs_fx PUBLIC vs_sim fx_pipeline fx_exec)
target_include_directories(vs_fx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vs_fx PUBLIC FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_VS_UNROLL=${VS_UNROLL})


add_executable(vs-analysis vs_analysis_main.cpp)
target_link_libraries(vs-analysis PRIVATE vs_fx fx_report)

add_executable(vs-ranges vs_ranges_main.cpp box_search.cpp)
target_link_libraries(vs-ranges PRIVATE vs_fx fx_verify)

add_executable(fx-bench fx_bench_main.cpp)
target_link_libraries(fx-bench PRIVATE fx_pipeline fx_exec fx_report)
target_compile_definitions(fx-bench PRIVATE FXSCALE_BIN="$<TARGET_FILE:fxscale>"
  FX_CLANGXX="${FX_CLANGXX}" FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(fx-bench fxscale)

add_executable(vs-verify vs_verify_main.cpp)
target_link_libraries(vs-verify PRIVATE vs_fx vs_fixed fx_verify)
target_compile_definitions(vs-verify PRIVATE FX_VS_EMIT_DIR="${VS_EMIT_DIR}"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")

# The same emitted code under UBSan (a test runs it over every case).
add_library(vs_emitted_ubsan STATIC ${VS_EMITTED} ${PROJECT_SOURCE_DIR}/runtime/fx_runtime.c)
target_include_directories(vs_emitted_ubsan PUBLIC ${VS_EMIT_DIR} ${PROJECT_SOURCE_DIR}/runtime)
add_dependencies(vs_emitted_ubsan vs_emitted) # its sources are vs_emitted's, generated in algorithm/fixed
target_compile_definitions(vs_emitted_ubsan PUBLIC FX_CHECKED=1)
target_compile_options(vs_emitted_ubsan PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic
                       -fsanitize=undefined -fno-sanitize-recover=all)
add_executable(vs-ubsan vs_ubsan_main.cpp ${VS_FIXED_DIR}/vs_fixed.cpp)
target_link_libraries(vs-ubsan PRIVATE vs_sim vs_emitted_ubsan)
target_include_directories(vs-ubsan PRIVATE ${VS_FIXED_DIR} ${PROJECT_SOURCE_DIR}/analyzer)
target_compile_options(vs-ubsan PRIVATE -fsanitize=undefined -fno-sanitize-recover=all)
target_link_options(vs-ubsan PRIVATE -fsanitize=undefined)

# The same emitted code counting its runtime calls (FX_COUNT_OPS), and the machine-time
# report in the form of the paper's Table 3 with the calibration of the cycle table.
add_library(vs_emitted_count STATIC ${VS_EMITTED})
target_include_directories(vs_emitted_count PUBLIC ${VS_EMIT_DIR})
add_dependencies(vs_emitted_count vs_emitted)
target_compile_definitions(vs_emitted_count PRIVATE FX_COUNT_OPS=1)
target_compile_options(vs_emitted_count PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
target_link_libraries(vs_emitted_count PUBLIC fx_runtime_nearest)
add_executable(vs-table3 vs_table3_main.cpp ${VS_FIXED_DIR}/vs_fixed.cpp)
target_link_libraries(vs-table3 PRIVATE vs_fx vs_emitted_count fx_cost fx_emit)
target_include_directories(vs-table3 PRIVATE ${VS_FIXED_DIR})
target_compile_definitions(vs-table3 PRIVATE FX_VS_EMIT_DIR="${VS_EMIT_DIR}"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")

# The measured inputs of the VS algorithm's HTML report (observed ranges, fixed against float
# over a flight); `fxscale report` writes reports/vs-report.html from them (scripts/fx main).
add_executable(vs-report-data vs_report_main.cpp)
target_link_libraries(vs-report-data PRIVATE vs_fx vs_fixed)

# The dense estimator's emitted code against its float original (reports/dense-fixed.md).
add_executable(vs-dense-fixed vs_dense_fixed_main.cpp)
target_link_libraries(vs-dense-fixed PRIVATE vs_fx vs_fixed_dense fx_verify)
target_compile_definitions(vs-dense-fixed PRIVATE FX_VS_EMIT_DENSE_DIR="${VS_EMIT_DENSE_DIR}"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")
