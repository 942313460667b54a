# host/: everything on the Linux side. Headers are included relative to this folder
# ("scr/scr_server.hpp", "cli/args.hpp").

# The TORCS scr_server protocol over UDP (scr/scr_server.hpp), on the sim/ codec and bridge.
add_library(cpsdrive_host_scr STATIC scr/scr_server.cpp)
target_include_directories(cpsdrive_host_scr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpsdrive_host_scr PUBLIC cpsdrive_sim_scr_bridge PRIVATE Boost::headers Threads::Threads)
cpsdrive_warnings(cpsdrive_host_scr)

# The option checks the CLI subcommands share (on CLI11) and their --json output (nlohmann-json).
add_library(cpsdrive_host_cli_args STATIC cli/args.cpp)
target_include_directories(cpsdrive_host_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpsdrive_host_cli_args PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json)
cpsdrive_warnings(cpsdrive_host_cli_args)

# The `cpsdrive` executable: main.cpp dispatches to the subcommands, one file each
# (cli/cmd_<name>.cpp registers itself), so a new subcommand is a new file.
file(GLOB cpsdrive_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
add_executable(cpsdrive cli/main.cpp ${cpsdrive_cli_commands})
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_cli_args cpsdrive_host_scr cpsdrive_host_can cpsdrive_sim_render
  cpsdrive_sim_driver cpsdrive_fw_messages cpsdrive_fw_e2e)
cpsdrive_warnings(cpsdrive)

# CAN: frames, candump -L logs, the bus interface and its back ends (in-process; SocketCAN).
add_library(cpsdrive_host_can STATIC can/can_frame.cpp can/candump_log.cpp can/bus.cpp can/inproc_bus.cpp
  can/fw_frame.cpp
  can/socketcan_bus.cpp can/log_replay.cpp)
target_include_directories(cpsdrive_host_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpsdrive_host_can PUBLIC Boost::headers Threads::Threads cpsdrive_fw_messages)
cpsdrive_warnings(cpsdrive_host_can)

# CAN bench (`cpsdrive can-bench`, docs/can-bench.md): raw vs project round trips, lossless throughput
# and the control step's bus load, measured on a SocketCAN interface (vcan inside User-Mode Linux).
add_library(cpsdrive_host_can_bench STATIC can/bench/ping_pong.cpp can/bench/throughput.cpp can/bench/bus_load.cpp)
target_include_directories(cpsdrive_host_can_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpsdrive_host_can_bench PUBLIC cpsdrive_host_can cpsdrive_fw_messages cpsdrive_fw_e2e
  Boost::headers Threads::Threads)
cpsdrive_warnings(cpsdrive_host_can_bench)
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_can_bench)
