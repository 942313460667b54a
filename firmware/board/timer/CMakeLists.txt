# firmware/board/timer: the AXI Timer model (host-only C++20): PG079's two counters in generate mode,
# computed in closed form from board time. The register names come from the driver's timer_regs.h.
add_library(cpsdrive_board_timer STATIC src/timer_model.cpp)
target_include_directories(cpsdrive_board_timer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                       ${PROJECT_SOURCE_DIR}/firmware/drivers/timer/include)
target_link_libraries(cpsdrive_board_timer PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_timer)
