# analyzer: the fxscale tool, one static library per pipeline stage and the driver.
# Link graph: ir <- frontend (Clang); ir <- range (Z3) <- scale <- roundoff, check, exec, emit; report (Clang's
# diagnostics rendering, llvm::json) <- driver; verify (exec, emit, dlopen) <- driver; cost
# (Clang: it parses the emitted C) <- driver. Only frontend, report, cost and driver include
# Clang headers; ir's parser uses LLVM's (llvm::Expected, the analyzer's error style). The shared clang-cpp and LLVM libraries are linked, not the
# static component libraries, to keep the build lean.

add_library(fx_ir STATIC ir/IR.cpp ir/Values.cpp ir/Printer.cpp ir/Parser.cpp ir/ParserBody.cpp ir/Lexer.cpp ir/Diag.cpp)
target_include_directories(fx_ir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fx_ir SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
target_link_libraries(fx_ir PUBLIC LLVM)

add_library(fx_frontend STATIC frontend/LowerDecl.cpp frontend/LowerExpr.cpp frontend/LowerStmt.cpp frontend/Names.cpp)
target_include_directories(fx_frontend SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_compile_definitions(fx_frontend PUBLIC ${LLVM_DEFINITIONS_LIST})
target_link_libraries(fx_frontend PUBLIC fx_ir clang-cpp LLVM)

add_library(fx_range STATIC range/Interval.cpp range/Affine.cpp range/Prover.cpp range/Interp.cpp
                            range/InterpExpr.cpp range/Flips.cpp range/Relate.cpp range/Parts.cpp range/Analysis.cpp)
target_link_libraries(fx_range PUBLIC fx_ir PkgConfig::Z3)

add_library(fx_scale STATIC scale/Scale.cpp scale/Bindings.cpp)
target_link_libraries(fx_scale PUBLIC fx_range)

add_library(fx_roundoff STATIC roundoff/Roundoff.cpp roundoff/Transfer.cpp roundoff/Form.cpp)
target_link_libraries(fx_roundoff PUBLIC fx_scale)

add_library(fx_check STATIC check/Check.cpp)
target_link_libraries(fx_check PUBLIC fx_scale)

add_library(fx_exec STATIC exec/Exec.cpp exec/ExecEval.cpp exec/Refute.cpp)
target_link_libraries(fx_exec PUBLIC fx_scale)

add_library(fx_emit STATIC emit/Emit.cpp emit/EmitCode.cpp emit/Reuse.cpp)
target_link_libraries(fx_emit PUBLIC fx_scale)

add_library(fx_report STATIC report/Text.cpp report/Json.cpp report/Diff.cpp report/Html.cpp)
target_compile_definitions(fx_report PUBLIC FX_VERSION="${PROJECT_VERSION}")
target_include_directories(fx_report SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_link_libraries(fx_report PUBLIC fx_scale clang-cpp LLVM)

add_library(fx_cost STATIC cost/Cost.cpp)
target_include_directories(fx_cost PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fx_cost SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_compile_definitions(fx_cost PUBLIC ${LLVM_DEFINITIONS_LIST}
  PRIVATE FX_CLANG_RESOURCE_DIR="${FX_CLANG_RESOURCE_DIR}" FX_VERSION="${PROJECT_VERSION}")
target_link_libraries(fx_cost PUBLIC clang-cpp LLVM)

add_library(fx_pipeline STATIC driver/Pipeline.cpp driver/Output.cpp driver/Target.cpp driver/Paths.cpp driver/Suppress.cpp)
target_compile_definitions(fx_pipeline PRIVATE
  FX_CLANG_RESOURCE_DIR="${FX_CLANG_RESOURCE_DIR}"
  FX_ANNOTATIONS_DIR="${PROJECT_SOURCE_DIR}/annotations"
  FX_RUNTIME_DIR="${PROJECT_SOURCE_DIR}/runtime")
target_link_libraries(fx_pipeline PUBLIC fx_frontend fx_roundoff fx_check fx_exec)

add_library(fx_verify STATIC verify/Verify.cpp verify/Build.cpp verify/Inputs.cpp verify/Output.cpp)
target_include_directories(fx_verify SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
target_link_libraries(fx_verify PUBLIC fx_scale fx_exec fx_emit fx_cost LLVM ${CMAKE_DL_LIBS}) # not the driver: it takes an analysis, whoever made it

add_executable(fxscale driver/main.cpp)
target_link_libraries(fxscale PRIVATE fx_pipeline fx_report fx_emit fx_verify fx_cost)
# An installed fxscale finds its runtime and annotations beside it (driver/Paths.h).
set_target_properties(fxscale PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
