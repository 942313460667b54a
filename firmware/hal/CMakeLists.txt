# firmware/hal: register access, processor controls and the board's memory map, the base of every
# portable driver. cpsdrive_fw_hal is for the hosted build (native code on the emulated board: an
# access is a call into the board's models); the rv32 images compile the same headers without
# CPSDRIVE_FW_HOSTED (an access is a volatile load or store).
add_library(cpsdrive_fw_hal INTERFACE)
target_include_directories(cpsdrive_fw_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(cpsdrive_fw_hal INTERFACE CPSDRIVE_FW_HOSTED=1)
