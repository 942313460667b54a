# Synthesizability checker tests (label: hls). hls/tools/hls_synth_check.py compiles each
# source with g++ -fno-exceptions -fno-rtti -O0 -fcallgraph-info=su -H and judges the
# diagnostics, header tree, object symbols and call graph (see its docstring).
#  - hls/synth_check/kernel_ddqn_top: the real kernel must be clean (exit 0).
#  - hls/synth_check/bad_*: each bad example must fail for the RIGHT reason: --expect makes
#    the checker exit 0 only if exactly the listed rules fired, so a bad example failing
#    for an unrelated reason (syntax error, missing header) makes the test fail.
#  - hls/synth_check/good_*: good examples must be clean.
set(_synth_check ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/hls/tools/hls_synth_check.py
    --cxx ${CMAKE_CXX_COMPILER})
set(_synth_dir ${CMAKE_CURRENT_SOURCE_DIR}/synth_check)

# 1. The real kernel: the top function's translation unit and every project header it uses.
cpsdrive_add_program_test(synth_check/kernel_ddqn_top LABEL hls
  COMMAND ${_synth_check} -I ${PROJECT_SOURCE_DIR}/hls/include
          ${PROJECT_SOURCE_DIR}/hls/src/ddqn_top.cpp)

# 2. Bad examples: <file stem> followed by the exact set of rules it must trigger.
set(_synth_bad_cases
  "bad_heap_new:heap"
  "bad_heap_malloc:heap"
  "bad_throw:exceptions"
  "bad_try_catch:exceptions"
  "bad_rtti_typeid:rtti"
  "bad_rtti_dynamic_cast:rtti,virtual"            # dynamic_cast needs a polymorphic class
  "bad_recursion_direct:recursion"
  "bad_recursion_mutual:recursion"
  "bad_virtual_call:virtual"
  "bad_virtual_dispatch_only:virtual"             # no vtable symbol: seen in the GIMPLE dump
  "bad_function_pointer:indirect-call"
  "bad_vla:dynamic-stack"
  "bad_static_init:cxx-runtime"
  "bad_std_array:stl-header"
  "bad_std_vector:stl-header,heap,exceptions"     # allocator + std::__throw_*
  "bad_std_string:stl-header,heap,exceptions"
  "bad_std_map:stl-header,heap,exceptions,recursion"  # _Rb_tree::_M_erase recurses
  "bad_header_after_guard:stl-header"             # <new> after <cmath>: found via -E -dI
)
foreach(_case IN LISTS _synth_bad_cases)
  string(REPLACE ":" ";" _parts "${_case}")
  list(GET _parts 0 _stem)
  list(GET _parts 1 _rules)
  string(REPLACE "," ";" _rules "${_rules}")
  set(_expect)
  foreach(_rule IN LISTS _rules)
    list(APPEND _expect --expect ${_rule})
  endforeach()
  cpsdrive_add_program_test(synth_check/${_stem} LABEL hls
    COMMAND ${_synth_check} ${_expect} ${_synth_dir}/${_stem}.cpp)
endforeach()

# The --expect mechanism itself: a syntax error must not pass as the expected rule.
cpsdrive_add_program_test(synth_check/expect_rejects_unrelated_failure LABEL hls
  COMMAND ${_synth_check} --expect heap ${_synth_dir}/broken_syntax.cpp)
set_tests_properties(hls/synth_check/expect_rejects_unrelated_failure PROPERTIES
  PASS_REGULAR_EXPRESSION "expectation NOT met: expected heap, fired compile-error")

# 3. Good examples: must be clean. good_c_headers includes <math.h>, <stdint.h> & co.,
# whose libstdc++ wrappers pull in <cmath>, <new>, <bits/stl_algobase.h>: not counted.
foreach(_stem IN ITEMS good_kernel good_c_headers)
  cpsdrive_add_program_test(synth_check/${_stem} LABEL hls
    COMMAND ${_synth_check} ${_synth_dir}/${_stem}.cpp)
endforeach()

# The command-line interface documents its rules.
cpsdrive_add_program_test(synth_check/help LABEL hls COMMAND ${_synth_check} --help)
set_tests_properties(hls/synth_check/help PROPERTIES
  PASS_REGULAR_EXPRESSION "stl-header")
