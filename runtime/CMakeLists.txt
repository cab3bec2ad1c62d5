# runtime: the C99 library emitted code includes. Built per rounding mode and in checked
# mode; warning-clean under gcc -std=c99 -Wall -Wextra -Werror -pedantic.
foreach(mode nearest truncate)
  if(mode STREQUAL nearest)
    set(r 0)
  else()
    set(r 1)
  endif()
  add_library(fx_runtime_${mode} STATIC fx_runtime.c)
  target_include_directories(fx_runtime_${mode} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fx_runtime_${mode} PRIVATE FX_ROUNDING=${r} PUBLIC FX_CHECKED=1)
  target_compile_options(fx_runtime_${mode} PRIVATE -std=c99 -Wall -Wextra -Werror -pedantic)
endforeach()
