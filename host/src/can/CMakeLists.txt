# host CAN layer (headers: host/include/cpsdrive/host/can/, sources here): frames, candump -L logs, the
# bus interface and its back ends (in-process; SocketCAN), and the bench of `cpsdrive can-bench`.
set(cpsdrive_host_include ${PROJECT_SOURCE_DIR}/host/include)

add_library(cpsdrive_host_can STATIC can_frame.cpp candump_log.cpp bus.cpp inproc_bus.cpp fw_frame.cpp
  socketcan_bus.cpp log_replay.cpp)
target_include_directories(cpsdrive_host_can PUBLIC ${cpsdrive_host_include})
target_link_libraries(cpsdrive_host_can PUBLIC Boost::headers Threads::Threads cpsdrive_fw_messages)
cpsdrive_warnings(cpsdrive_host_can)

# CAN bench (`cpsdrive can-bench`, docs/can-bench.md): raw vs project round trips, lossless throughput
# and the control step's bus load, measured on a SocketCAN interface (vcan inside User-Mode Linux).
add_library(cpsdrive_host_can_bench STATIC bench/ping_pong.cpp bench/throughput.cpp bench/bus_load.cpp)
target_include_directories(cpsdrive_host_can_bench PUBLIC ${cpsdrive_host_include})
target_link_libraries(cpsdrive_host_can_bench PUBLIC cpsdrive_host_can cpsdrive_fw_messages cpsdrive_fw_e2e cpsdrive_base
  Boost::headers Threads::Threads)
cpsdrive_warnings(cpsdrive_host_can_bench)

# The bridge between the emulated board's CAN controller and a host bus (in-process or SocketCAN): its
# own library, so the CLI's tools do not pull in board code.
add_library(cpsdrive_host_can_board STATIC board_can_bridge.cpp)
target_include_directories(cpsdrive_host_can_board PUBLIC ${cpsdrive_host_include})
target_link_libraries(cpsdrive_host_can_board PUBLIC cpsdrive_host_can cpsdrive_board_sja1000)
cpsdrive_warnings(cpsdrive_host_can_board)
