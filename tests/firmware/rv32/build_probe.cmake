# cmake -DCASE=<text|ram|float|ctor|fit> -DPROBE_DIR=<tests/firmware/rv32/probe> -DSOURCE_DIR=<repo>
#       -DWORK=<dir> -DGENERATOR=<cmake generator> -P build_probe.cmake
# Configures and builds the probe project (probe/CMakeLists.txt) for one case in a fresh folder and
# fails, with the build's output, when the build fails: the expected-failure tests match that output.
cmake_minimum_required(VERSION 3.25)
foreach(v CASE PROBE_DIR SOURCE_DIR WORK GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "build_probe.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${PROBE_DIR} -B ${WORK} -G ${GENERATOR} -DCASE=${CASE}
                        -DCPSDRIVE_SOURCE_DIR=${SOURCE_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "probe '${CASE}': configure failed\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "probe '${CASE}': build failed")
endif()
message(STATUS "probe '${CASE}': built")
