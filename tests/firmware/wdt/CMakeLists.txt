# Tests of the AXI Timebase WDT (label firmware): the model alone (legacy mode, PG128 and the core's
# behaviour), the driver on the model through the hosted processor and the INTC (first stage, reset,
# kicks, the two-register stop, the reset cause at the next boot).
cpsdrive_add_catch_test(test_wdt_model LABEL firmware SOURCES test_wdt_model.cpp LIBS cpsdrive_board_wdt)
cpsdrive_add_catch_test(test_wdt_driver LABEL firmware SOURCES test_wdt_driver.cpp
                        LIBS cpsdrive_fw_wdt cpsdrive_fw_intc cpsdrive_board_wdt cpsdrive_board_intc)
