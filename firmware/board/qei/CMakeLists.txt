# firmware/board/qei: the quadrature encoder interface model (host-only C++20) and the simulated
# wheel that drives it. The register names come from the driver's qei_regs.h (one spelling of the map).
add_library(cpsdrive_board_qei STATIC src/qei_model.cpp src/wheel_motion.cpp)
target_include_directories(cpsdrive_board_qei PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/firmware/drivers/qei/include)
target_link_libraries(cpsdrive_board_qei PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_qei)
