# cmake -DPYTHON=<py> -DGENERATOR=<gen_can_db.py> -DDBC=<dbc> -DBUILT=<dir> -DWORK=<dir>
#       -P generator_determinism.cmake
# Runs the generator twice into fresh folders and requires byte-identical outputs, identical also to
# the ones the build compiled (BUILT): the codec is a function of the DBC alone.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
foreach(run a b)
  execute_process(COMMAND ${PYTHON} ${GENERATOR} ${DBC} ${WORK}/${run} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "generator run ${run} failed: ${err}")
  endif()
endforeach()
foreach(f include/cpsdrive/fw/can_db.h can_db_raw.cpp can_db_phys.cpp)
  foreach(other ${WORK}/b ${BUILT})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a/${f} ${other}/${f} RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "${f} differs between ${WORK}/a and ${other}")
    endif()
  endforeach()
  file(SIZE ${WORK}/a/${f} size)
  message(STATUS "${f}: ${size} bytes, identical in both runs and in the build")
endforeach()
