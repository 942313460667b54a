# Strict warnings for project code (never applied to third-party headers, which come in as SYSTEM).
function(cpsdrive_warnings target)
  set(scope PRIVATE)
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_compile_options(${target} ${scope} -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
  # HLS kernel code labels its loops (for synthesis reports) and carries `#pragma HLS`
  # directives: both are meaningful to Vitis HLS and unused by g++.
  target_compile_options(${target} ${scope} -Wno-unused-label -Wno-unknown-pragmas)
  if(CPSDRIVE_WERROR)
    target_compile_options(${target} ${scope} -Werror)
  endif()
endfunction()
