# cpsdrive: hardware/software co-design platform for an FPGA-based autonomous-driving ECU.
# One CMake project; each top-level folder is one box of the architecture (README.md, "What is here").
cmake_minimum_required(VERSION 3.25)
project(cpsdrive VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CpsdriveOptions)
include(CpsdriveWarnings)
include(CpsdriveSanitizers)
include(CpsdriveDependencies)

enable_testing()
include(CpsdriveTesting)

add_subdirectory(base)
add_subdirectory(hls)
add_subdirectory(sim)
if(CPSDRIVE_RTL AND NOT CPSDRIVE_FUZZ)
  include(CpsdriveVerilator)
  add_subdirectory(rtl)  # before firmware/: the board's co-simulation wrappers link the Verilated models
endif()
add_subdirectory(firmware)
add_subdirectory(host)

if(CPSDRIVE_FUZZ)
  add_subdirectory(tests/fuzz)  # the libFuzzer build: only the fuzz targets (scripts/fuzz.sh)
elseif(CPSDRIVE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
