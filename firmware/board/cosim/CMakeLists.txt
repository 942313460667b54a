# firmware/board/cosim: the board's peripherals as Verilated RTL (rtl/) behind the same register
# interface as the C++ models (board::peripheral and the device_ports host sides), so the firmware's
# unchanged drivers run on either. Host-only C++20; the Verilated models are cpsdrive_rtl_models.
add_library(cpsdrive_board_cosim STATIC src/verilated_block.cpp src/uart16550_rtl.cpp src/qei_rtl.cpp
                                        src/gpio_rtl.cpp)
target_include_directories(cpsdrive_board_cosim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_cosim PUBLIC cpsdrive_board_core cpsdrive_board_uart16550 cpsdrive_board_qei
                                           PRIVATE cpsdrive_rtl_models)
cpsdrive_warnings(cpsdrive_board_cosim)

# The UART wrapper on the mutant UART of rtl/CMakeLists.txt, for tests/rtl's expected failure only.
if(TARGET cpsdrive_rtl_models_mutant)
  add_library(cpsdrive_board_cosim_uart_mutant STATIC src/verilated_block.cpp src/uart16550_rtl.cpp)
  target_include_directories(cpsdrive_board_cosim_uart_mutant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(cpsdrive_board_cosim_uart_mutant PUBLIC cpsdrive_board_core cpsdrive_board_uart16550
                                                         PRIVATE cpsdrive_rtl_models_mutant)
  cpsdrive_warnings(cpsdrive_board_cosim_uart_mutant)
endif()
