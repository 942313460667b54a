# Tests of the IMU block (label firmware): the model alone against its register map, the driver
# running on the model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_imu_model LABEL firmware SOURCES test_imu_model.cpp LIBS cpsdrive_board_imu)
cpsdrive_add_catch_test(test_imu_driver LABEL firmware SOURCES test_imu_driver.cpp
                        LIBS cpsdrive_fw_imu cpsdrive_board_imu)

# The driver's source for rv32imc/ilp32: it must compile and call no libgcc routine (the check
# script is the QEI tests').
find_program(CPSDRIVE_RV32_CXX riscv64-unknown-elf-g++)
find_program(CPSDRIVE_RV32_NM riscv64-unknown-elf-nm)
get_property(imu_sources GLOBAL PROPERTY CPSDRIVE_FW_PART_imu_SOURCES)
get_property(imu_includes GLOBAL PROPERTY CPSDRIVE_FW_PART_imu_INCLUDES)
string(REPLACE ";" "|" imu_sources "${imu_sources}")
cpsdrive_add_program_test(imu_driver_builds_for_rv32 LABEL firmware
  COMMAND ${CMAKE_COMMAND} -DCXX=${CPSDRIVE_RV32_CXX} -DNM=${CPSDRIVE_RV32_NM}
          "-DINCLUDES=${imu_includes}|${PROJECT_SOURCE_DIR}/firmware/hal/include" "-DSOURCES=${imu_sources}"
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rv32 -DREJECT=libgcc -P ${PROJECT_SOURCE_DIR}/tests/firmware/can/rv32_no_float.cmake)
