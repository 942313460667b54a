# firmware/board/gpio: the AXI GPIO model (host-only C++20): PG144's two channels, the LEDs the host
# reads and the switches it sets, the input-change interrupt. The register names come from the
# driver's gpio_regs.h.
add_library(cpsdrive_board_gpio STATIC src/gpio_model.cpp)
target_include_directories(cpsdrive_board_gpio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${PROJECT_SOURCE_DIR}/firmware/drivers/gpio/include)
target_link_libraries(cpsdrive_board_gpio PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_gpio)
