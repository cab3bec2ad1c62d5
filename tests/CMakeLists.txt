# tests: GoogleTest units and lit + FileCheck goldens, all run by ctest.
include(GoogleTest)

add_executable(vs_tests algorithm/vs_model_test.cpp algorithm/vs_filter_test.cpp)
target_link_libraries(vs_tests PRIVATE vs_sim GTest::gtest_main)
gtest_discover_tests(vs_tests DISCOVERY_TIMEOUT 60)
# The program of the paper's Fig. 3, in float and in the emitted fixed-point code.
add_executable(vs_program_tests algorithm/vs_program_test.cpp)
target_link_libraries(vs_program_tests PRIVATE vs_fixed GTest::gtest_main)
gtest_discover_tests(vs_program_tests DISCOVERY_TIMEOUT 60)

# The algorithm sources (the input fxscale reads) compile warning-free under both compilers.
foreach(cxx g++ ${FX_CLANGXX})
  get_filename_component(cxx_name ${cxx} NAME)
  add_test(NAME algorithm_compiles_${cxx_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/algorithm/compile_check.sh ${cxx}
                   ${CMAKE_SOURCE_DIR})
endforeach()

# vs-sim: bad input prints what it accepts and exits 2.
add_test(NAME vs_sim_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/algorithm/bad_input.sh $<TARGET_FILE:vs-sim>)
# vs-sim --impl fixed: outside the fixed-point envelope it refuses (exit 2), inside it runs clean.
add_test(NAME vs_sim_fixed_envelope
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/algorithm/fixed_envelope.sh $<TARGET_FILE:vs-sim>)

# The dense estimator's emitted code (double-word covariance) flown a few times in each case
# against float: the checked build counts no overflow and no fx::range violation.
add_test(NAME vs_dense_fixed
         COMMAND $<TARGET_FILE:vs-dense-fixed> --runs 3 --no-eva --check --out ${CMAKE_CURRENT_BINARY_DIR}/dense-fixed-test.md)

# lit suites (tests/*/ with .cpp, .c goldens).
set(FX_FXSCALE $<TARGET_FILE:fxscale>)
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py.configured @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py.configured)
# The VS algorithm against its accepted analysis: fails (and prints what moved) when a change
# of the algorithm or of fxscale moves a price, a range, an error bound or a finding;
# `scripts/fx baseline` accepts the new run after review.
# The shipped targets' cycle tables are what the calibration against the paper's Table 3
# writes (scripts/fx calibrate regenerates them).
add_test(NAME vs_calibration COMMAND $<TARGET_FILE:vs-table3> --check-targets ${PROJECT_SOURCE_DIR}/runtime/targets)
# The installable package and an example project built against it (examples/lowpass).
add_test(NAME example_package COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/example_package.sh
         ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/example-package)
add_test(NAME vs_baseline COMMAND ${PROJECT_SOURCE_DIR}/scripts/vs-baseline $<TARGET_FILE:fxscale>)
# The re-scaling loop on copies of the VS algorithm: fxscale diff names exactly the values
# whose price moved (checked against the two JSON reports by the script itself).
add_test(NAME rescale_loop COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/rescale.py $<TARGET_FILE:fxscale>
         --src ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/rescale-loop
         --report ${CMAKE_CURRENT_BINARY_DIR}/rescale-loop.md)
add_test(NAME lit COMMAND ${Python3_EXECUTABLE} ${FX_LIT} -sv ${CMAKE_CURRENT_BINARY_DIR})

# The analyzer's units: domains, prices, error bounds against the reference interpreter.
add_executable(analyzer_tests unit/support.cpp unit/prover_test.cpp unit/natural_order_test.cpp unit/interval_test.cpp unit/affine_test.cpp
                              unit/scale_test.cpp unit/roundoff_test.cpp unit/verify_test.cpp unit/values_test.cpp unit/ops_test.cpp
                              unit/align_test.cpp unit/transfer_test.cpp)
target_link_libraries(analyzer_tests PRIVATE fx_pipeline fx_frontend fx_check fx_exec fx_verify GTest::gtest_main)
target_compile_definitions(analyzer_tests PRIVATE
  FX_CLANG_RESOURCE_DIR="${FX_CLANG_RESOURCE_DIR}"
  FX_ANNOTATIONS_DIR="${PROJECT_SOURCE_DIR}/annotations")
gtest_discover_tests(analyzer_tests DISCOVERY_TIMEOUT 60)

# The VS algorithm through fxscale's frontend and interpreter equals the compiled code.
add_executable(vs_ir_tests unit/vs_ir_test.cpp)
target_link_libraries(vs_ir_tests PRIVATE vs_fx GTest::gtest_main)
gtest_discover_tests(vs_ir_tests DISCOVERY_TIMEOUT 60)

# The box search that splits vs-ranges' slack into envelope and analysis.
add_executable(box_search_tests unit/box_search_test.cpp ${PROJECT_SOURCE_DIR}/bench/box_search.cpp)
target_link_libraries(box_search_tests PRIVATE fx_pipeline fx_exec fx_verify GTest::gtest_main)
target_include_directories(box_search_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
gtest_discover_tests(box_search_tests DISCOVERY_TIMEOUT 60)

# The fixed-point runtime against exact references, under both roundings.
foreach(mode nearest truncate)
  add_executable(runtime_${mode}_tests runtime/runtime_${mode}_test.cpp)
  target_link_libraries(runtime_${mode}_tests PRIVATE fx_runtime_${mode} GTest::gtest_main)
  gtest_discover_tests(runtime_${mode}_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX ${mode}.)
endforeach()

# The emitted fixed-point VS code under UBSan over every case: no undefined behaviour, no
# overflow, no violated fx::range.
add_test(NAME vs_emitted_ubsan COMMAND $<TARGET_FILE:vs-ubsan>)

# Random-program differential testing (tests/fuzz/fxfuzz.py): a seeded run of 200 programs
# through fxscale verify; any wrong code, crash or hang fails. The long run is the main job's
# (reports/fuzz.md).
add_test(NAME fuzz_seeded
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fxfuzz.py $<TARGET_FILE:fxscale>
                 --count 200 --seed 1 --jobs 2 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeded)
set_tests_properties(fuzz_seeded PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 1800)
# The same generator with FX_WIDE on random values (double words), 100 programs of seed 3.
add_test(NAME fuzz_seeded_wide
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fxfuzz.py $<TARGET_FILE:fxscale>
                 --count 100 --seed 3 --jobs 2 --wide --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeded_wide)
set_tests_properties(fuzz_seeded_wide PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 1800)
# The same generator on a truncating target (--rounding=truncate: every floor a one-sided
# rounding of the error bounds), 100 programs of seed 5.
add_test(NAME fuzz_seeded_truncate
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fxfuzz.py $<TARGET_FILE:fxscale>
                 --count 100 --seed 5 --jobs 2 --rounding truncate --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeded_truncate)
set_tests_properties(fuzz_seeded_truncate PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 1800)

# Random table kernels (the idiom range/Parts.cpp analyses value by value: int i = (int)s;
# kT[i], s - i), 20 of seed 1, verified on both targets with random inputs and inputs either
# side of every boundary of s, where the fixed-point index can differ from the exact one.
add_test(NAME fuzz_tables
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fxtables.py $<TARGET_FILE:fxscale>
                 --annotations ${PROJECT_SOURCE_DIR}/annotations --seed 1 --count 20
                 --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_tables)
set_tests_properties(fuzz_tables PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 900)

# The outside corpus (tests/corpus/): every kernel analysed, emitted, compiled warning-free
# by gcc and clang, linked with the runtime and verified under both targets.
add_test(NAME corpus
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/corpus.py $<TARGET_FILE:fxscale>
                 ${PROJECT_SOURCE_DIR}/runtime ${CMAKE_CURRENT_BINARY_DIR}/corpus --trials 200)
set_tests_properties(corpus PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}" TIMEOUT 1800)
