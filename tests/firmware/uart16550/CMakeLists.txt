# Tests of the 16550 UART (label firmware): the model alone against the PC16550D's rules, the driver
# running on the model through the hosted processor, and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_uart16550_model LABEL firmware SOURCES test_uart16550_model.cpp
                        LIBS cpsdrive_board_uart16550)
cpsdrive_add_catch_test(test_uart16550_driver LABEL firmware SOURCES test_uart16550_driver.cpp
                        LIBS cpsdrive_fw_uart16550 cpsdrive_board_uart16550)

# The same driver source for the soft MCU: it compiles and needs no soft-float routine.
cpsdrive_fw_parts_build_for_rv32(uart16550_driver_builds_for_rv32 PARTS uart16550)
