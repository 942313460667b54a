# Tests of firmware/ (label firmware), one folder per part: the CAN message set, each driver against
# its peripheral model, the board, the control application, the rv32 images.
# cpsdrive_fw_parts_build_for_rv32(<test name> PARTS <portable parts...> [REJECT libgcc])
# A test that compiles the parts' sources for the soft MCU (rv32imc, ilp32, the firmware's freestanding
# flags, the rv32 images' small libc for string.h) and fails, naming them, if an object needs a
# soft-float routine, or with REJECT libgcc any compiler support routine (64-bit division included):
# tests/firmware/can/rv32_no_float.cmake.
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
function(cpsdrive_fw_parts_build_for_rv32 name)
  cmake_parse_arguments(ARG "" "REJECT" "PARTS" ${ARGN})
  set(sources "")
  set(includes "${PROJECT_SOURCE_DIR}/firmware/hal/include|${PROJECT_SOURCE_DIR}/firmware/rv32/libc/include")
  foreach(part ${ARG_PARTS})
    get_property(part_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_SOURCES)
    get_property(part_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_INCLUDES)
    if(NOT part_sources)
      message(FATAL_ERROR "cpsdrive_fw_parts_build_for_rv32(${name}): no portable part '${part}' (firmware/)")
    endif()
    list(APPEND sources ${part_sources})
    foreach(d ${part_includes})
      string(APPEND includes "|${d}")
    endforeach()
  endforeach()
  string(REPLACE ";" "|" sources "${sources}")
  cpsdrive_add_program_test(${name} LABEL firmware
    COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM} "-DINCLUDES=${includes}"
            "-DSOURCES=${sources}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32_${name} -DREJECT=${ARG_REJECT}
            -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
endfunction()

add_subdirectory(can)
foreach(part board uart16550 sja1000 intc timer wdt gpio qei imu accel rv32core app rv32)
  add_subdirectory(${part})
endforeach()
