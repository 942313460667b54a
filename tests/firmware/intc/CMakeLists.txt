# Tests of the AXI INTC (label firmware): the model alone against PG099, the driver on the model through
# the hosted processor, the ECU's timer, GPIO and watchdog interrupts dispatched through it, and the
# four AXI drivers' rv32 build.
cpsdrive_add_catch_test(test_intc_model LABEL firmware SOURCES test_intc_model.cpp LIBS cpsdrive_board_intc)
cpsdrive_add_catch_test(test_intc_driver LABEL firmware SOURCES test_intc_driver.cpp
                        LIBS cpsdrive_fw_intc cpsdrive_board_intc)
cpsdrive_add_catch_test(test_intc_board LABEL firmware SOURCES test_intc_board.cpp
                        LIBS cpsdrive_fw_intc cpsdrive_fw_timer cpsdrive_fw_gpio cpsdrive_fw_wdt cpsdrive_board_intc
                             cpsdrive_board_timer cpsdrive_board_gpio cpsdrive_board_wdt)

# The four AXI drivers (intc, timer, wdt, gpio) compile for the soft MCU and need no soft-float routine.
cpsdrive_fw_parts_build_for_rv32(axi_drivers_build_for_rv32_without_float PARTS intc timer wdt gpio)
