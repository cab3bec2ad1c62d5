# fxscaleFunctions.cmake: fxscale_add_kernels, the build's way to turn annotated float C++
# into a library of scaled integer C99. Used by the VS algorithm in this tree (bench/) and,
# installed, by `find_package(fxscale)` (fxscaleConfig.cmake; examples/ shows a project).
#
#   fxscale_add_kernels(<target>
#       SOURCES <file>...            annotated float C++ (relative to BASE_DIR)
#       [KERNELS <regex>]            emit only the FX_KERNELs whose name matches
#       [TARGET_DESC <name|file>]    the target description (default malachite3)
#       [BASELINE <file>]            an accepted `fxscale analyze --format json` run: its prices
#                                    are kept where they still fit (`--lock`); a price that must
#                                    move fails the build, naming the value
#       [OUT <dir>]                  where the C goes (default <binary dir>/<target>)
#       [BASE_DIR <dir>]             where fxscale runs, and the sources are named from
#                                    (default CMAKE_CURRENT_SOURCE_DIR; a baseline names its
#                                    sources as they were given then)
#       [FLAGS <flag>...]            compile flags of the sources for the analysis (-std, -I, -D)
#       [EMIT_OPTIONS <option>...]   further options of fxscale emit (--unroll=4, --no-reuse)
#       [DEPENDS <file>...]          further inputs (headers the sources include)
#       [CHECKED]                    build the runtime in checked mode (overflows counted)
#       [VERIFY <trials>])           after each emit, run `fxscale verify` on the same sources,
#                                    prices and options with that many calls per kernel: a
#                                    difference above its bound (or any verify failure) fails
#                                    the build, so wrong code never reaches the library
#
# Re-analyses and re-emits when a source, a DEPENDS file, the baseline, the target
# description or fxscale itself changes, then rebuilds the library. <target> is a static
# library of the emitted units (one <stem>_fx.c per source), fx_types.c and the runtime,
# with OUT and the runtime's headers as its public include directories. The generated C
# files are listed in <target>_FX_C_SOURCES (parent scope), for builds of the same code
# with other flags.
#
# Expects FXSCALE_EXECUTABLE, FXSCALE_RUNTIME_DIR and (optionally) FXSCALE_TOOL_TARGET (the
# in-tree fxscale target, so that a rebuilt tool re-emits).
function(fxscale_add_kernels target)
  cmake_parse_arguments(FX "CHECKED" "KERNELS;TARGET_DESC;BASELINE;OUT;BASE_DIR;VERIFY" "SOURCES;FLAGS;DEPENDS;EMIT_OPTIONS"
                        ${ARGN})
  if(FX_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "fxscale_add_kernels(${target}): unknown arguments: ${FX_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT FX_SOURCES)
    message(FATAL_ERROR "fxscale_add_kernels(${target}): SOURCES is required")
  endif()
  if(NOT FX_TARGET_DESC)
    set(FX_TARGET_DESC malachite3)
  endif()
  if(NOT FX_OUT)
    set(FX_OUT ${CMAKE_CURRENT_BINARY_DIR}/${target})
  endif()
  # One folder per call: emit replaces in its folder what it wrote there, so a second
  # library's emit would remove the first one's files (and CMake sees two rules for one file).
  get_filename_component(fx_out_abs "${FX_OUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  get_property(fx_outs GLOBAL PROPERTY FXSCALE_OUT_DIRS)
  foreach(pair IN LISTS fx_outs)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 other_dir)
    list(GET pair 1 other_target)
    if(other_dir STREQUAL fx_out_abs)
      message(FATAL_ERROR "fxscale_add_kernels(${target}): OUT ${fx_out_abs} is also the folder of "
                          "fxscale_add_kernels(${other_target}); give each library a folder of its own")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY FXSCALE_OUT_DIRS "${fx_out_abs}=${target}")
  if(NOT FX_BASE_DIR)
    set(FX_BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  endif()

  # The target description: a name from the runtime's targets/, or a file.
  if(FX_TARGET_DESC MATCHES "/" OR FX_TARGET_DESC MATCHES "\\.target$")
    get_filename_component(desc ${FX_TARGET_DESC} ABSOLUTE BASE_DIR ${FX_BASE_DIR})
  else()
    set(desc ${FXSCALE_RUNTIME_DIR}/targets/${FX_TARGET_DESC}.target)
  endif()
  if(NOT EXISTS ${desc})
    message(FATAL_ERROR "fxscale_add_kernels(${target}): no target description '${FX_TARGET_DESC}' (${desc})")
  endif()
  file(STRINGS ${desc} rounding REGEX "^rounding:")
  set(round FX_ROUND_NEAREST)
  if(rounding MATCHES "truncate")
    set(round FX_ROUND_TRUNCATE)
  endif()

  # The outputs, known from the inputs: emit writes one unit per source.
  set(c_files ${FX_OUT}/fx_types.c)
  set(outputs ${FX_OUT}/fx_types.c ${FX_OUT}/fx_types.h)
  set(abs_sources)
  foreach(src ${FX_SOURCES})
    get_filename_component(stem ${src} NAME_WE)
    string(REGEX REPLACE "[^A-Za-z0-9_]" "_" stem "${stem}")
    string(REGEX REPLACE "__+" "_" stem "${stem}")
    list(APPEND c_files ${FX_OUT}/${stem}_fx.c)
    list(APPEND outputs ${FX_OUT}/${stem}_fx.c ${FX_OUT}/${stem}_fx.h)
    get_filename_component(a ${src} ABSOLUTE BASE_DIR ${FX_BASE_DIR})
    list(APPEND abs_sources ${a})
  endforeach()
  # what emit and verify share: the sources, target, options, kernels and accepted prices
  set(args ${FX_SOURCES} --target=${desc} ${FX_EMIT_OPTIONS})
  if(FX_KERNELS)
    list(APPEND args "--kernels=${FX_KERNELS}")
  endif()
  set(deps ${abs_sources} ${FX_DEPENDS} ${desc})
  if(FX_BASELINE)
    get_filename_component(baseline ${FX_BASELINE} ABSOLUTE BASE_DIR ${FX_BASE_DIR})
    if(NOT EXISTS ${baseline})
      string(REPLACE ";" " " srcs "${FX_SOURCES}")
      string(REPLACE ";" " " flags "${FX_FLAGS}")
      message(FATAL_ERROR "fxscale_add_kernels(${target}): no baseline ${baseline}. Accept the first one, "
                          "in ${FX_BASE_DIR}, with:\n  fxscale analyze ${srcs} --baseline ${FX_BASELINE} --accept -- ${flags}")
    endif()
    list(APPEND args --lock ${baseline})
    list(APPEND deps ${baseline})
  endif()
  if(FXSCALE_TOOL_TARGET)
    list(APPEND deps ${FXSCALE_TOOL_TARGET})
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    BYPRODUCTS ${FX_OUT}/prices.md ${FX_OUT}/prices.csv
    COMMAND ${FXSCALE_EXECUTABLE} emit ${args} -o ${FX_OUT} -- ${FX_FLAGS}
    WORKING_DIRECTORY ${FX_BASE_DIR}
    DEPENDS ${deps}
    COMMENT "fxscale emit: ${target} (${FX_SOURCES})"
    VERBATIM)

  # VERIFY: the emitted code against its float original, each time it is emitted; the
  # library is built from the emitted C only after that passed (verify.stamp).
  if(FX_VERIFY)
    if(NOT FX_VERIFY MATCHES "^[1-9][0-9]*$")
      message(FATAL_ERROR "fxscale_add_kernels(${target}): VERIFY takes a number of calls per kernel, not '${FX_VERIFY}'")
    endif()
    add_custom_command(
      OUTPUT ${FX_OUT}/verify.stamp
      COMMAND ${FXSCALE_EXECUTABLE} verify ${args} --trials=${FX_VERIFY} -- ${FX_FLAGS}
      COMMAND ${CMAKE_COMMAND} -E touch ${FX_OUT}/verify.stamp
      WORKING_DIRECTORY ${FX_BASE_DIR}
      DEPENDS ${outputs} ${deps}
      COMMENT "fxscale verify: ${target} (${FX_VERIFY} calls per kernel)"
      VERBATIM)
    add_custom_target(${target}_verify DEPENDS ${FX_OUT}/verify.stamp)
  endif()

  # The runtime, compiled with the target's rounding (fx_types.h sets it for the emitted
  # units; fx_runtime.c gets it here).
  set(rt ${CMAKE_CURRENT_BINARY_DIR}/${target}_fx_runtime.c)
  file(WRITE ${rt}.in "/* generated by fxscale_add_kernels: the runtime with the target's rounding */\n"
                      "#define FX_ROUNDING ${round}\n#include \"${FXSCALE_RUNTIME_DIR}/fx_runtime.c\"\n")
  configure_file(${rt}.in ${rt} COPYONLY)

  add_library(${target} STATIC ${c_files} ${rt})
  if(FX_VERIFY)
    add_dependencies(${target} ${target}_verify)
  endif()
  target_include_directories(${target} PUBLIC ${FX_OUT} ${FXSCALE_RUNTIME_DIR})
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  if(FX_CHECKED)
    target_compile_definitions(${target} PUBLIC FX_CHECKED=1)
  endif()
  # the headers' to_raw/from_raw conversions (fx_convert.h) call floor and round
  find_library(FXSCALE_LIBM m)
  if(FXSCALE_LIBM)
    target_link_libraries(${target} PUBLIC ${FXSCALE_LIBM})
  endif()
  set(${target}_FX_C_SOURCES ${c_files} PARENT_SCOPE)
endfunction()
