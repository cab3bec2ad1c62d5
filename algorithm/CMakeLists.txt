# algorithm: the VS workload (vs/, read by fxscale), its truth simulation (sim/) and its
# fixed-point build (fixed/: the code fxscale emits from vs/).

add_library(vs_algorithm STATIC vs/vs_blocks.cpp vs/vs_dense.cpp vs/vs_split.cpp)
target_include_directories(vs_algorithm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vs)
target_link_libraries(vs_algorithm PUBLIC fx_annotations)
target_compile_options(vs_algorithm PRIVATE -Werror)

add_library(vs_sim STATIC sim/trajectory.cpp sim/sim_truth.cpp sim/sim_run.cpp)
target_include_directories(vs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim)
target_link_libraries(vs_sim PUBLIC vs_algorithm Eigen3::Eigen Threads::Threads)

add_subdirectory(fixed)

add_executable(vs-sim sim/vs_sim_main.cpp)
target_link_libraries(vs-sim PRIVATE vs_sim vs_fixed)

add_executable(vs-table2 sim/vs_table2_main.cpp)
target_link_libraries(vs-table2 PRIVATE vs_sim vs_fixed)
