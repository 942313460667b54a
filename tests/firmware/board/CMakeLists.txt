# The emulated board's core (label firmware): bus, memories, time, the hosted processor.
cpsdrive_add_catch_test(test_fw_board_core LABEL firmware SOURCES test_board_core.cpp LIBS cpsdrive_board_core)
cpsdrive_add_catch_test(test_fw_hosted_ecu LABEL firmware SOURCES test_hosted_ecu.cpp
                        LIBS cpsdrive_board_hosted_ecu cpsdrive_fw_messages cpsdrive_hls)
target_compile_definitions(test_fw_hosted_ecu PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The rv32 image of the ECU firmware on the board's instruction-set model.
get_property(cpsdrive_ecu_elf GLOBAL PROPERTY CPSDRIVE_RV32_IMAGE_ecu_firmware_ELF)
cpsdrive_add_catch_test(test_fw_rv32_ecu LABEL firmware SOURCES test_rv32_ecu.cpp
                        LIBS cpsdrive_board_rv32_ecu cpsdrive_board_hosted_ecu cpsdrive_fw_messages)
target_compile_definitions(test_fw_rv32_ecu PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CPSDRIVE_ECU_ELF="${cpsdrive_ecu_elf}")
add_dependencies(test_fw_rv32_ecu ecu_firmware)
