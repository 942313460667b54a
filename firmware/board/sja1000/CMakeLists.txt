# firmware/board/sja1000: the model of the board's CAN controller, an SJA1000 in PeliCAN mode
# (host-only C++20; docs/firmware-sja1000.md). Frames, their buffer layouts and bit lengths; the
# acceptance filter; the RX FIFO; the fault confinement counters; the register model and its protocol.
add_library(cpsdrive_board_sja1000 STATIC
  src/sja1000_frame.cpp
  src/sja1000_acceptance.cpp
  src/sja1000_rx_fifo.cpp
  src/sja1000_model.cpp
  src/sja1000_model_bus.cpp)
target_include_directories(cpsdrive_board_sja1000 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# can_frame.h / can_bits.h (the firmware's frame and its bit lengths) live in firmware/include.
target_include_directories(cpsdrive_board_sja1000 PUBLIC ${PROJECT_SOURCE_DIR}/firmware/include)
target_link_libraries(cpsdrive_board_sja1000 PUBLIC cpsdrive_board_core)
cpsdrive_warnings(cpsdrive_board_sja1000)
