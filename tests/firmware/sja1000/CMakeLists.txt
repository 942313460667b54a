# Tests of the CAN controller (label firmware): the SJA1000 model alone against its datasheet, the
# driver running on the model through the hosted processor, the bridge between the model and a host
# bus (two boards on an in-process bus), and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_sja1000_model LABEL firmware
  SOURCES test_model_registers.cpp test_model_rx.cpp test_model_tx.cpp test_model_errors.cpp
  LIBS cpsdrive_board_sja1000)
cpsdrive_add_catch_test(test_sja1000_driver LABEL firmware SOURCES test_sja1000_driver.cpp
  LIBS cpsdrive_fw_sja1000 cpsdrive_board_sja1000)

# The bridge (host/src/can, library cpsdrive_host_can_board).
cpsdrive_add_catch_test(test_board_can_bridge LABEL firmware SOURCES test_board_can_bridge.cpp
  LIBS cpsdrive_host_can_board cpsdrive_fw_sja1000 cpsdrive_board_sja1000)

# The same driver sources for rv32imc/ilp32 with the firmware's freestanding flags: they must compile
# and need no soft-float routine (the check script is the CAN tests'). string.h comes from the rv32
# images' small libc.
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
get_property(can_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_sja1000_SOURCES)
get_property(can_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_sja1000_INCLUDES)
string(REPLACE ";" "|" can_sources "${can_sources}")
string(REPLACE ";" "|" can_includes "${can_includes}")
set(can_rv32_includes "${can_includes}|${PROJECT_SOURCE_DIR}/firmware/hal/include|${PROJECT_SOURCE_DIR}/firmware/rv32/libc/include")
cpsdrive_add_program_test(sja1000_driver_builds_for_rv32 LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM}
          "-DINCLUDES=${can_rv32_includes}" "-DSOURCES=${can_sources}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32 -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
