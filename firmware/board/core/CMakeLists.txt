# firmware/board/core: the emulated board's bus, clock, memories and the hosted processor model
# (host-only C++20). Every peripheral model library links it; the hal hooks the hosted firmware
# calls are defined here.
add_library(cpsdrive_board_core STATIC src/board_bus.cpp src/memory_region.cpp src/hosted_cpu.cpp)
target_include_directories(cpsdrive_board_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_board_core PUBLIC cpsdrive_fw_hal)
cpsdrive_warnings(cpsdrive_board_core)
