# firmware/board/wdt: the AXI Timebase WDT model, legacy mode (host-only C++20): PG128's two-register
# enable, fixed expiry windows on the timebase, first stage (WDS, interrupt) and second stage (reset
# output, WRS). The register names come from the driver's wdt_regs.h.
add_library(cpsdrive_board_wdt STATIC src/wdt_model.cpp)
target_include_directories(cpsdrive_board_wdt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                     ${PROJECT_SOURCE_DIR}/firmware/drivers/wdt/include)
target_link_libraries(cpsdrive_board_wdt PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_wdt)
