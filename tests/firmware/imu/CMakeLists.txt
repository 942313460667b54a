# Tests of the IMU block (label firmware): the model alone against its register map, the driver
# running on the model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_imu_model LABEL firmware SOURCES test_imu_model.cpp LIBS cpsdrive_board_imu)
cpsdrive_add_catch_test(test_imu_driver LABEL firmware SOURCES test_imu_driver.cpp
                        LIBS cpsdrive_fw_imu cpsdrive_board_imu)

# The driver's source for the soft MCU: it compiles and needs no libgcc routine.
cpsdrive_fw_parts_build_for_rv32(imu_driver_builds_for_rv32 PARTS imu REJECT libgcc)
