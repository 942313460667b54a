# Tests of the AXI Timer (label firmware): the model alone against PG079, the driver on the model through
# the hosted processor and the INTC (tick count and spacing, 64-bit timestamps across the wrap).
cpsdrive_add_catch_test(test_timer_model LABEL firmware SOURCES test_timer_model.cpp LIBS cpsdrive_board_timer)
cpsdrive_add_catch_test(test_timer_driver LABEL firmware SOURCES test_timer_driver.cpp
                        LIBS cpsdrive_fw_timer cpsdrive_fw_intc cpsdrive_board_timer cpsdrive_board_intc)
