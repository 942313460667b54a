# The emulated board's core (label firmware): bus, memories, time, the hosted processor.
cpsdrive_add_catch_test(test_fw_board_core LABEL firmware SOURCES test_board_core.cpp LIBS cpsdrive_board_core)
