# Tests of the 16550 UART (label firmware): the model alone against the PC16550D's rules, the driver
# running on the model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_uart16550_model LABEL firmware SOURCES test_uart16550_model.cpp
                        LIBS cpsdrive_board_uart16550)
cpsdrive_add_catch_test(test_uart16550_driver LABEL firmware SOURCES test_uart16550_driver.cpp
                        LIBS cpsdrive_fw_uart16550 cpsdrive_board_uart16550)

# The same driver source for rv32imc/ilp32 with the firmware's freestanding flags: it must compile
# and need no soft-float routine (the check script is the CAN tests').
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
get_property(uart_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_uart16550_SOURCES)
get_property(uart_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_uart16550_INCLUDES)
string(REPLACE ";" "|" uart_sources "${uart_sources}")
cpsdrive_add_program_test(uart16550_driver_builds_for_rv32 LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM}
          "-DINCLUDES=${uart_includes}|${PROJECT_SOURCE_DIR}/firmware/hal/include" "-DSOURCES=${uart_sources}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32 -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
