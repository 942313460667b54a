# Tests of the hls/ component (label: hls): the native fixed-point type, the synthesizability
# checker, the kernel against its golden model, and the C-simulation test bench.

# Unit tests of cpsdrive's native bit-accurate fixed-point type (hls/include/cpsdrive/hls/native_fixed.hpp).
cpsdrive_add_catch_test(hls_fixed_tests LABEL hls SOURCES test_native_fixed.cpp LIBS cpsdrive_hls)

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

# Unit tests of the DDQN kernel and its golden model, the C-simulation test bench, and the
# proof that the test bench fails when a golden value is perturbed.
cpsdrive_add_catch_test(hls_kernel_tests LABEL hls
  SOURCES test_qnet_forward.cpp test_qnet_backward.cpp test_ddqn_update.cpp test_weight_image.cpp
          test_fpga_estimate.cpp test_train_convergence.cpp test_large_margin.cpp
  LIBS cpsdrive_golden cpsdrive_hls_tools)

# The C-simulation fast paths (hls/include/cpsdrive/hls/csim_fast.hpp) against the plain loops.
cpsdrive_add_catch_test(hls_csim_fast_tests LABEL hls SOURCES test_csim_fast.cpp LIBS cpsdrive_golden)

cpsdrive_add_program_test(csim_testbench LABEL hls COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 10000)
cpsdrive_add_expected_failure(csim_testbench_fails_on_perturbed_golden LABEL hls
  REGEX "\\[FAIL\\] forward: max \\|Q - Q_float\\|"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 200 --perturb-golden 123:0.05)
cpsdrive_add_expected_failure(csim_testbench_rejects_bad_flag LABEL hls
  REGEX "unknown option '--bogus'"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --bogus)
cpsdrive_add_expected_failure(csim_testbench_rejects_negative_count LABEL hls
  REGEX "--states: value '-5' is not a whole number"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states -5)
# A golden value pushed to infinity gives a non-finite difference, which compares false with any
# bound: the test bench must count it as a failure, not skip past it (issue 9).
cpsdrive_add_expected_failure(csim_testbench_fails_on_non_finite_difference LABEL hls
  REGEX "\\[FAIL\\] forward: max \\|Q - Q_float\\| +1 differences are NaN or infinite"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 200 --perturb-golden 0:1e300)
# A perturbation past the last Q-value would perturb nothing: refused (exit 2), not a silent pass.
cpsdrive_add_expected_failure(csim_testbench_rejects_perturbation_past_the_end LABEL hls
  REGEX "--perturb-golden: index 1800 is past the last Q-value \\(200 states x 9 actions = 1800\\)"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 200 --perturb-golden 1800:1)
# A NaN delta would make every comparison false: refused on the command line.
cpsdrive_add_expected_failure(csim_testbench_rejects_nan_perturbation LABEL hls
  REGEX "--perturb-golden: expected INDEX:DELTA, got '0:nan'"
  COMMAND $<TARGET_FILE:cpsdrive-hls-csim> --states 200 --perturb-golden 0:nan)

# Differential test of the native fixed-point type against Xilinx's ap_fixed on the API added
# after the first campaign (division, bitwise, bit/range access, to_string, C-integer operand
# widths, unsigned types, mixed-sign and AP_SAT_SYM comparisons). Only in a build configured
# with -DCPSDRIVE_AP_FIXED_INCLUDE_DIR (the Xilinx headers are not part of this repository);
# half_stub.h stands in for Vitis' hls_half.h. Xilinx's own code is not held to our warnings.
if(CPSDRIVE_AP_FIXED_INCLUDE_DIR)
  add_executable(hls_ap_fixed_diff ap_fixed_diff/diff_native_vs_ap_fixed.cpp)
  target_include_directories(hls_ap_fixed_diff PRIVATE ${PROJECT_SOURCE_DIR}/hls/include)
  target_include_directories(hls_ap_fixed_diff SYSTEM PRIVATE ${CPSDRIVE_AP_FIXED_INCLUDE_DIR})
  target_compile_options(hls_ap_fixed_diff PRIVATE
    -include ${CMAKE_CURRENT_SOURCE_DIR}/ap_fixed_diff/half_stub.h -w)
  cpsdrive_add_program_test(ap_fixed_diff LABEL hls COMMAND $<TARGET_FILE:hls_ap_fixed_diff>)
endif()
