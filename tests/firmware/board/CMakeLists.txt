# The emulated board's core (label firmware): bus, memories, time, the hosted processor.
cpsdrive_add_catch_test(test_fw_board_core LABEL firmware SOURCES test_board_core.cpp LIBS cpsdrive_board_core)
cpsdrive_add_catch_test(test_fw_hosted_ecu LABEL firmware SOURCES test_hosted_ecu.cpp
                        LIBS cpsdrive_board_hosted_ecu cpsdrive_fw_messages cpsdrive_hls)
target_compile_definitions(test_fw_hosted_ecu PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
