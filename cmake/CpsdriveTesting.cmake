# cpsdrive_add_catch_test(<name> LABEL <component> SOURCES <files...> [LIBS <targets...>])
# Builds one Catch2 test program, registers each TEST_CASE with CTest and tags it with the
# component label (base, hls, sim, scr, cli, rl, can, uml, firmware, hil, rtl) so `ctest -L hls` runs one part.
# Every -O0 test program reuses one precompiled Catch2 header: parsing catch.hpp costs about 1.5 s per
# test source, a precompiled one 0.3 s, and the suite has about 110 test sources per preset. The header
# is built with the test programs' flags (-O0, the project's warnings: -Wpedantic changes the predefined
# macros; the preset's sanitizers), as GCC requires to use it.
if(CPSDRIVE_BUILD_TESTS AND NOT TARGET cpsdrive_catch_pch)
  add_library(cpsdrive_catch_pch OBJECT ${CMAKE_CURRENT_LIST_DIR}/catch_pch.cpp)
  target_link_libraries(cpsdrive_catch_pch PRIVATE Catch2::Catch2)
  cpsdrive_warnings(cpsdrive_catch_pch)
  target_compile_options(cpsdrive_catch_pch PRIVATE -O0)
  target_precompile_headers(cpsdrive_catch_pch PRIVATE <catch2/catch.hpp>)
endif()

function(cpsdrive_add_catch_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    message(FATAL_ERROR "cpsdrive_add_catch_test(${name}): LABEL is required")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain ${ARG_LIBS})
  cpsdrive_warnings(${name})
  # Test programs compile at -O0 in every preset: a test file (Catch2's macros, many small cases) is
  # expensive to optimise and cheap to run; at -O0 it compiles in 0.65x the time of -O3 and 0.5x that
  # of -O1 with the sanitizers. The code under test, in the project's libraries, keeps the preset's
  # optimisation. The hls tests instantiate the header-only kernel themselves, so they keep it too
  # (docs/testing.md, "Build time").
  if(NOT ARG_LABEL STREQUAL "hls")
    target_compile_options(${name} PRIVATE -O0)
    target_precompile_headers(${name} REUSE_FROM cpsdrive_catch_pch)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${ARG_LABEL}/" PROPERTIES LABELS ${ARG_LABEL})
endfunction()

# cpsdrive_add_program_test(<name> LABEL <component> COMMAND <cmd...> [WILL_FAIL])
# Registers a plain program (a C-simulation test bench, a checker script) as one CTest test.
function(cpsdrive_add_program_test name)
  cmake_parse_arguments(ARG "WILL_FAIL" "LABEL" "COMMAND" ${ARGN})
  add_test(NAME "${ARG_LABEL}/${name}" COMMAND ${ARG_COMMAND})
  set_tests_properties("${ARG_LABEL}/${name}" PROPERTIES LABELS ${ARG_LABEL})
  if(ARG_WILL_FAIL)
    set_tests_properties("${ARG_LABEL}/${name}" PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

# cpsdrive_add_expected_failure(<name> LABEL <component> REGEX <regex> COMMAND <cmd...>)
# A test that passes only if COMMAND fails cleanly and prints something matching REGEX.
function(cpsdrive_add_expected_failure name)
  cmake_parse_arguments(ARG "" "LABEL;REGEX" "COMMAND" ${ARGN})
  string(REPLACE ";" "@@" cmd "${ARG_COMMAND}")  # a list cannot cross -D intact
  add_test(NAME "${ARG_LABEL}/${name}"
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DEXPECT_REGEX=${ARG_REGEX}"
                   -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  set_tests_properties("${ARG_LABEL}/${name}" PROPERTIES LABELS ${ARG_LABEL})
endfunction()

include(CpsdriveUml)  # cpsdrive_add_uml_test: SocketCAN tests inside User-Mode Linux
