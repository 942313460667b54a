# cmake -DCMD="prog@@arg@@..." -DEXPECT_REGEX="..." -P ExpectFailure.cmake
# Passes only when the command exits non-zero (but does not crash on a signal) AND its output
# matches EXPECT_REGEX, so a check that must fail cannot pass by failing for another reason.
if(NOT DEFINED CMD OR NOT DEFINED EXPECT_REGEX)
  message(FATAL_ERROR "ExpectFailure.cmake needs -DCMD=... and -DEXPECT_REGEX=...")
endif()
string(REPLACE "@@" ";" CMD "${CMD}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a failure, but the command succeeded")
endif()
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "the command did not fail cleanly: ${rc}")
endif()
# CMake wraps the text of a message() from a script at its own width, and where depends on the length
# of the paths in it (the build folder's): match the text with every run of white space made one space
# too, so a message broken across lines still matches.
string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}${err}")
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}" AND NOT "${flat}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "the command failed (exit ${rc}) but its output does not match '${EXPECT_REGEX}'")
endif()
message(STATUS "failed as expected (exit ${rc}), output matches '${EXPECT_REGEX}'")
