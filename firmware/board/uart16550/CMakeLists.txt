# firmware/board/uart16550: the 16550 UART model (host-only C++20): PC16550D register semantics as
# Xilinx's AXI UART 16550 implements them, line timing in board time, the host's side of the line.
# The register names come from the driver's uart16550_regs.h (one spelling of the datasheet).
add_library(cpsdrive_board_uart16550 STATIC src/uart16550_model.cpp)
target_include_directories(cpsdrive_board_uart16550 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                           ${PROJECT_SOURCE_DIR}/firmware/drivers/uart16550/include)
target_link_libraries(cpsdrive_board_uart16550 PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_uart16550)
