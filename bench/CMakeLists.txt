# bench: programs that measure fxscale on the VS algorithm and write reports/.
add_library(vs_fx STATIC vs_fx.cpp)
target_link_libraries(vs_fx PUBLIC vs_sim fx_pipeline fx_exec)
target_include_directories(vs_fx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vs_fx PUBLIC FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(vs-speedcheck vs_speedcheck.cpp)
target_link_libraries(vs-speedcheck PRIVATE vs_fx)

add_executable(vs-analysis vs_analysis_main.cpp)
target_link_libraries(vs-analysis PRIVATE vs_fx fx_report)

add_executable(vs-ranges vs_ranges_main.cpp)
target_link_libraries(vs-ranges PRIVATE vs_fx)

add_executable(fx-bench fx_bench_main.cpp)
target_link_libraries(fx-bench PRIVATE fx_pipeline fx_exec)
target_compile_definitions(fx-bench PRIVATE FXSCALE_BIN="$<TARGET_FILE:fxscale>"
  FX_CLANGXX="${FX_CLANGXX}" FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(fx-bench fxscale)
