# firmware/board/intc: the AXI INTC model (host-only C++20): PG099's registers, level-sensitive inputs
# sampled after every bus step, the output line to the processor. The register names come from the
# driver's intc_regs.h (one spelling of the product guide).
add_library(cpsdrive_board_intc STATIC src/intc_model.cpp)
target_include_directories(cpsdrive_board_intc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${PROJECT_SOURCE_DIR}/firmware/drivers/intc/include)
target_link_libraries(cpsdrive_board_intc PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_intc)
