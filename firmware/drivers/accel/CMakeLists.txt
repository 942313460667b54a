# firmware/drivers/accel: the DDQN accelerator's register map (Vitis ap_ctrl_hs layout), its
# generated-style register driver (XDdqn_top_*) and the firmware's operations on it (ddqn_accel_*).
# The op and status codes are the kernel's own (hls/include/cpsdrive/hls/ddqn_status.hpp).
add_library(cpsdrive_fw_accel_regs INTERFACE)  # the register map alone, for the board's model
target_include_directories(cpsdrive_fw_accel_regs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_fw_accel_regs INTERFACE cpsdrive_fw_hal)
cpsdrive_fw_part(accel SOURCES ddqn_accel.cpp EXTRA_INCLUDES ${PROJECT_SOURCE_DIR}/hls/include)
