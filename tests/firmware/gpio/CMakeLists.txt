# Tests of the AXI GPIO (label firmware): the model alone against PG144, the driver on the model through
# the hosted processor and the INTC (LEDs as written, one event per reset-switch press).
cpsdrive_add_catch_test(test_gpio_model LABEL firmware SOURCES test_gpio_model.cpp LIBS cpsdrive_board_gpio)
cpsdrive_add_catch_test(test_gpio_driver LABEL firmware SOURCES test_gpio_driver.cpp
                        LIBS cpsdrive_fw_gpio cpsdrive_fw_intc cpsdrive_board_gpio cpsdrive_board_intc)
