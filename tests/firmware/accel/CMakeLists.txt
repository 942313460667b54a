# The DDQN accelerator model and its firmware driver (label firmware).
cpsdrive_add_catch_test(test_fw_accel LABEL firmware SOURCES test_accel.cpp
                        LIBS cpsdrive_fw_accel cpsdrive_board_accel cpsdrive_hls)
target_compile_definitions(test_fw_accel PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
