# Tests of the AXI INTC (label firmware): the model alone against PG099, the driver on the model through
# the hosted processor, the ECU's timer, GPIO and watchdog interrupts dispatched through it, and the
# four AXI drivers' rv32 build.
cpsdrive_add_catch_test(test_intc_model LABEL firmware SOURCES test_intc_model.cpp LIBS cpsdrive_board_intc)
cpsdrive_add_catch_test(test_intc_driver LABEL firmware SOURCES test_intc_driver.cpp
                        LIBS cpsdrive_fw_intc cpsdrive_board_intc)
cpsdrive_add_catch_test(test_intc_board LABEL firmware SOURCES test_intc_board.cpp
                        LIBS cpsdrive_fw_intc cpsdrive_fw_timer cpsdrive_fw_gpio cpsdrive_fw_wdt cpsdrive_board_intc
                             cpsdrive_board_timer cpsdrive_board_gpio cpsdrive_board_wdt)

# The four AXI drivers (intc, timer, wdt, gpio) compile for the soft MCU (rv32imc, ilp32, freestanding,
# no C++ standard library) and need no soft-float routine: the same check as the CAN raw path's.
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
set(axi_parts intc timer wdt gpio)
set(axi_sources "")
set(axi_includes "${PROJECT_SOURCE_DIR}/firmware/hal/include")
foreach(part ${axi_parts})
  get_property(part_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_SOURCES)
  get_property(part_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_${part}_INCLUDES)
  list(APPEND axi_sources ${part_sources})
  string(APPEND axi_includes "|${part_includes}")
endforeach()
if(NOT axi_sources)
  message(FATAL_ERROR "tests/firmware/intc: the parts ${axi_parts} must be defined (firmware/) before the tests")
endif()
string(REPLACE ";" "|" axi_sources "${axi_sources}")
cpsdrive_add_program_test(axi_drivers_build_for_rv32_without_float LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM} "-DINCLUDES=${axi_includes}"
          "-DSOURCES=${axi_sources}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32_axi
          -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
