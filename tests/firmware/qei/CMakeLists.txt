# Tests of the quadrature encoder interface (label firmware): the model alone against its register
# map, the driver's wheel arithmetic against 64-bit reference arithmetic, the driver running on the
# model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_qei_model LABEL firmware SOURCES test_qei_model.cpp LIBS cpsdrive_board_qei)
cpsdrive_add_catch_test(test_qei_units LABEL firmware SOURCES test_qei_units.cpp LIBS cpsdrive_fw_qei)
cpsdrive_add_catch_test(test_qei_driver LABEL firmware SOURCES test_qei_driver.cpp
                        LIBS cpsdrive_fw_qei cpsdrive_board_qei)

# The driver's sources for the soft MCU: they compile and need no libgcc routine at all (no soft float,
# and no 64-bit division: the wheel arithmetic is built from 32-bit divisions).
cpsdrive_fw_parts_build_for_rv32(qei_driver_builds_for_rv32 PARTS qei REJECT libgcc)
