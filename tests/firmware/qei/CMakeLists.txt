# Tests of the quadrature encoder interface (label firmware): the model alone against its register
# map, the driver's wheel arithmetic against 64-bit reference arithmetic, the driver running on the
# model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_qei_model LABEL firmware SOURCES test_qei_model.cpp LIBS cpsdrive_board_qei)
cpsdrive_add_catch_test(test_qei_units LABEL firmware SOURCES test_qei_units.cpp LIBS cpsdrive_fw_qei)
cpsdrive_add_catch_test(test_qei_driver LABEL firmware SOURCES test_qei_driver.cpp
                        LIBS cpsdrive_fw_qei cpsdrive_board_qei)

# The driver's sources for rv32imc/ilp32 with the firmware's freestanding flags: they must compile
# and need no libgcc routine at all (no soft float, and no 64-bit division: the wheel arithmetic
# is built from 32-bit divisions), checked on the objects' undefined symbols.
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
get_property(qei_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_qei_SOURCES)
get_property(qei_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_qei_INCLUDES)
string(REPLACE ";" "|" qei_sources "${qei_sources}")
cpsdrive_add_program_test(qei_driver_builds_for_rv32 LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM}
          "-DINCLUDES=${qei_includes}|${PROJECT_SOURCE_DIR}/firmware/hal/include" "-DSOURCES=${qei_sources}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32 -DREJECT=libgcc -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
