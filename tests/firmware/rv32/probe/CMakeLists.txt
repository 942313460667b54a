# A stand-alone project that builds small rv32 images with cpsdrive_add_rv32_image, one case per
# configure (-DCASE=...), so that the image checks can be shown to bite without putting a failing
# image into the main build (tests/firmware/rv32/build_probe.cmake drives it at test time):
#   text   a 2 KiB constant table under TEXT_BUDGET 1024          -> fails, naming the text budget
#   ram    a 3 KiB array under RAM_BUDGET 4096 (2 KiB of it stack) -> fails, naming the RAM budget
#   float  double arithmetic                                      -> fails, naming the soft-float routines
#   ctor   a static object with a run-time constructor            -> fails, naming .init_array
#   fit    the table and the array under the default budgets, and the double arithmetic with
#          ALLOW_FLOAT                                            -> builds (the cases above fail for
#                                                                    their reason, not the project's)
cmake_minimum_required(VERSION 3.25)
project(cpsdrive_rv32_probe NONE)
if(NOT CPSDRIVE_SOURCE_DIR)
  message(FATAL_ERROR "pass -DCPSDRIVE_SOURCE_DIR=<the cpsdrive repository>")
endif()
include(${CPSDRIVE_SOURCE_DIR}/cmake/CpsdriveRv32.cmake)

if(CASE STREQUAL "text")
  cpsdrive_add_rv32_image(probe_text SOURCES probe_main.cpp big_table.cpp TEXT_BUDGET 1024)
elseif(CASE STREQUAL "ram")
  cpsdrive_add_rv32_image(probe_ram SOURCES probe_main.cpp big_array.cpp RAM_BUDGET 4096 STACK_SIZE 2048)
elseif(CASE STREQUAL "float")
  cpsdrive_add_rv32_image(probe_float SOURCES probe_main.cpp uses_double.cpp)
elseif(CASE STREQUAL "ctor")
  cpsdrive_add_rv32_image(probe_ctor SOURCES probe_main.cpp static_ctor.cpp)
elseif(CASE STREQUAL "fit")
  cpsdrive_add_rv32_image(probe_fit_table SOURCES probe_main.cpp big_table.cpp)
  cpsdrive_add_rv32_image(probe_fit_array SOURCES probe_main.cpp big_array.cpp)
  cpsdrive_add_rv32_image(probe_float_allowed SOURCES probe_main.cpp uses_double.cpp ALLOW_FLOAT)
else()
  message(FATAL_ERROR "CASE must be text, ram, float, ctor or fit (got '${CASE}')")
endif()
