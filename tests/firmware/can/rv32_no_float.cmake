# cmake -DCXX=<riscv64-unknown-elf-g++> -DNM=<riscv64-unknown-elf-nm> -DSOURCES=<a.cpp|b.cpp> -DINCLUDES=<d|d>
#       -DWORK=<dir> -P rv32_no_float.cmake
# Compiles SOURCES for the soft MCU (rv32imc, ilp32: no floating-point unit, so any float or double
# arithmetic becomes a call into libgcc's soft-float routines) with the firmware's freestanding flags,
# and fails, naming them, if any object needs a soft-float routine (__adddf3, __extendsfdf2, __fixdfsi,
# ...). The raw CAN path must pass; the physical path must not (the expected-failure twin).
# -DREJECT=libgcc (the QEI and IMU drivers) is stricter: any compiler support routine (libgcc's
# __-prefixed functions, 64-bit division __divdi3 / __udivdi3 included) fails; memset and memcpy (the C
# library the image links) are allowed.
cmake_minimum_required(VERSION 3.25)
if(NOT CXX OR NOT EXISTS "${CXX}")
  message(FATAL_ERROR "riscv64-unknown-elf-g++ not found: scripts/install-deps.sh installs gcc-riscv64-unknown-elf")
endif()
string(REPLACE "|" ";" sources "${SOURCES}")
string(REPLACE "|" ";" dirs "${INCLUDES}")
set(include_flags)
foreach(d ${dirs})
  list(APPEND include_flags -I${d})
endforeach()
file(MAKE_DIRECTORY ${WORK})
set(problems "")
foreach(src ${sources})
  get_filename_component(name ${src} NAME_WE)
  set(obj ${WORK}/${name}.o)
  execute_process(COMMAND ${CXX} -std=c++20 -Os -march=rv32imc -misa-spec=2.2 -mabi=ilp32 -ffreestanding
                          -fno-exceptions -fno-rtti -fno-threadsafe-statics -nostdinc++ -Wall -Wextra -Werror
                          ${include_flags} -c ${src} -o ${obj}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${src} does not compile for rv32:\n${err}")
  endif()
  execute_process(COMMAND ${NM} -u ${obj} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${obj}")
  endif()
  if(REJECT STREQUAL "libgcc")
    # nm -u lines read "U <symbol>": a helper is an undefined symbol that starts with "__".
    string(REGEX MATCHALL "U __[A-Za-z0-9_]+" helpers "${undefined}")
    list(TRANSFORM helpers REPLACE "^U " "")
    if(helpers)
      list(REMOVE_DUPLICATES helpers)
      string(APPEND problems "${name}: needs ${helpers}\n")
    endif()
  else()
    string(REGEX MATCHALL "__[a-z]+[sdt]f[0-9]?" soft_float "${undefined}")
    if(soft_float)
      list(REMOVE_DUPLICATES soft_float)
      string(APPEND problems "${name}: needs soft-float ${soft_float}\n")
    endif()
  endif()
endforeach()
if(problems)
  if(REJECT STREQUAL "libgcc")
    message(FATAL_ERROR "compiler support routines on the rv32 path:\n${problems}")
  endif()
  message(FATAL_ERROR "floating point on the rv32 path:\n${problems}")
endif()
if(REJECT STREQUAL "libgcc")
  message(STATUS "compiled for rv32imc/ilp32 without any libgcc routine: ${sources}")
else()
  message(STATUS "compiled for rv32imc/ilp32 without any soft-float routine: ${sources}")
endif()
