# firmware/board/accel: the DDQN accelerator IP model (Vitis ap_ctrl_hs control block, BRAM windows,
# AXI master) with the hls/ kernel in C-simulation behind it (host-only).
add_library(cpsdrive_board_accel STATIC src/ddqn_accel_model.cpp)
target_include_directories(cpsdrive_board_accel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_accel PUBLIC cpsdrive_board_core PRIVATE cpsdrive_fw_accel_regs cpsdrive_hls
                      cpsdrive_hls_tools)
cpsdrive_warnings(cpsdrive_board_accel)
