# cmake [-DMUTATION=<name> -DDBC=<dbc> -DWORK=<dir> -DPYTHON=<py> -DGENERATOR=<gen_can_db.py>]
#       [-DCXX=<compiler> -DSOURCE=<file.cpp> -DINCLUDES=<dir|dir|...> [-DDEFINE=NAME=VALUE]]
#       -P mutate_and_generate.cmake
# With MUTATION: copies the DBC with one named change applied (below), generates its codec into
# WORK/generated and fails with the generator's message if it refuses. With CXX: then compiles SOURCE
# (syntax only) against WORK/generated (first) and INCLUDES, with DEFINE, and fails with the compiler's
# messages if it does not compile. Exit 0 when everything went through. The expected-failure tests of
# tests/firmware/can use it to show that a change on one side alone is caught.
cmake_minimum_required(VERSION 3.25)
set(include_flags)
if(DEFINED MUTATION)
  if(MUTATION STREQUAL "beam")  # one beam more: SENSOR_BEAMS_A gains beam_9 in its free bits 52..61
    set(from " SG_ beam_3 : 42|10@1+ (0.2,0) [0|200] \"m\" ECU\n")
    set(to "${from} SG_ beam_9 : 52|10@1+ (0.2,0) [0|200] \"m\" ECU\n")
  elseif(MUTATION STREQUAL "action")  # one action more: ACTUATION.action 0..9
    set(from "SG_ action : 12|4@1+ (1,0) [0|8]")
    set(to "SG_ action : 12|4@1+ (1,0) [0|9]")
  elseif(MUTATION STREQUAL "observation")  # rel_speed no longer part of the observation
    set(from "BA_ \"ObservationIndex\" SG_ 273 rel_speed 15;\n")
    set(to "")
  elseif(MUTATION STREQUAL "overlap")  # rel_speed moved onto gap's bits
    set(from "SG_ rel_speed : 28|14@1-")
    set(to "SG_ rel_speed : 20|14@1-")
  else()
    message(FATAL_ERROR "unknown MUTATION '${MUTATION}'")
  endif()
  file(READ ${DBC} text)
  string(REPLACE "${from}" "${to}" mutated "${text}")
  if(mutated STREQUAL text)
    message(FATAL_ERROR "mutation '${MUTATION}' did not apply: '${from}' is not in ${DBC}")
  endif()
  file(MAKE_DIRECTORY ${WORK})
  file(WRITE ${WORK}/mutated.dbc "${mutated}")
  execute_process(COMMAND ${PYTHON} ${GENERATOR} ${WORK}/mutated.dbc ${WORK}/generated
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the generator refused the mutated DBC (${MUTATION}):\n${out}${err}")
  endif()
  list(APPEND include_flags -I${WORK}/generated/include)
endif()
if(DEFINED CXX)
  string(REPLACE "|" ";" dirs "${INCLUDES}")
  foreach(d ${dirs})
    list(APPEND include_flags -I${d})
  endforeach()
  set(define_flags)
  if(DEFINED DEFINE)
    set(define_flags -D${DEFINE})
  endif()
  execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only ${define_flags} ${include_flags} ${SOURCE}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SOURCE} does not compile:\n${out}${err}")
  endif()
endif()
message(STATUS "generated and compiled without complaint")
