# firmware/board/ecu: the assembled ECU board (every model mapped and wired) and the hosted runner
# that runs the firmware (firmware/app) natively on it. The rv32 runner is rv32_ecu (rv32/ images on
# the instruction-set model, cpsdrive_board_rv32_ecu).
add_library(cpsdrive_board_ecu STATIC src/ecu_board.cpp)
target_include_directories(cpsdrive_board_ecu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_ecu PUBLIC cpsdrive_board_core cpsdrive_board_intc cpsdrive_board_timer
  cpsdrive_board_wdt cpsdrive_board_gpio cpsdrive_board_uart16550 cpsdrive_board_sja1000 cpsdrive_board_qei
  cpsdrive_board_imu cpsdrive_board_accel)
cpsdrive_warnings(cpsdrive_board_ecu)

add_library(cpsdrive_board_hosted_ecu STATIC src/hosted_ecu.cpp)
target_include_directories(cpsdrive_board_hosted_ecu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_hosted_ecu PUBLIC cpsdrive_board_ecu cpsdrive_fw_app)
cpsdrive_warnings(cpsdrive_board_hosted_ecu)

add_library(cpsdrive_board_rv32_ecu STATIC src/rv32_ecu.cpp)
target_include_directories(cpsdrive_board_rv32_ecu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_rv32_ecu PUBLIC cpsdrive_board_ecu cpsdrive_board_rv32)
cpsdrive_warnings(cpsdrive_board_rv32_ecu)
