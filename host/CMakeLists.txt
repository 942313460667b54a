# host/: everything on the Linux side. Libraries keep their public headers under
# include/cpsdrive/host/<part>/ and their sources under src/<part>/; the CLI program (cli/) is an
# application and keeps its private headers beside its sources.

# The TORCS scr_server protocol (include/cpsdrive/host/scr/): the message codec, the bridge between
# the simulated world and scr_server's sensors and controls, and the UDP server (Boost.Asio).
add_library(cpsdrive_host_scr STATIC src/scr/scr_codec.cpp src/scr/scr_bridge.cpp src/scr/scr_server.cpp)
target_include_directories(cpsdrive_host_scr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_host_scr PUBLIC cpsdrive_sim_env cpsdrive_base PRIVATE Boost::headers Threads::Threads)
cpsdrive_warnings(cpsdrive_host_scr)

# The option checks the CLI subcommands share (on CLI11) and their --json output (nlohmann-json).
add_library(cpsdrive_host_cli_args STATIC cli/args.cpp cli/config_file.cpp)
target_include_directories(cpsdrive_host_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cpsdrive_host_cli_args PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json cpsdrive_base)
cpsdrive_warnings(cpsdrive_host_cli_args)

# The `cpsdrive` executable: main.cpp dispatches to the subcommands, one file each
# (cli/cmd_<name>.cpp registers itself), so a new subcommand is a new file.
file(GLOB cpsdrive_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
add_executable(cpsdrive cli/main.cpp cli/rl_options.cpp cli/uml_rerun.cpp ${cpsdrive_cli_commands})
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_cli_args cpsdrive_host_scr cpsdrive_host_can cpsdrive_sim_render
  cpsdrive_sim_driver cpsdrive_fw_messages cpsdrive_fw_e2e cpsdrive_base cpsdrive_host_rl_fixed cpsdrive_host_rl_platoon)
cpsdrive_warnings(cpsdrive)

# CAN: frames, candump -L logs, the bus interface and its back ends, the bench (src/can/CMakeLists.txt;
# headers in include/cpsdrive/host/can, included as "cpsdrive/host/can/...").
add_subdirectory(src/can)
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_can_bench)

# The ECU's UART telemetry on the monitoring machine, behind `cpsdrive monitor` (src/monitor/CMakeLists.txt;
# headers in include/cpsdrive/host/monitor, docs/monitor.md).
add_subdirectory(src/monitor)
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_monitor)

# RL trainer core (src/rl/CMakeLists.txt; headers in include/cpsdrive/host/rl): the q_backend interface,
# the Eigen float back end, replay, the DQN trainer and CartPole-v1 (docs/rl-trainer.md).
add_subdirectory(src/rl)

# The ECU as a node of a HIL run (include/cpsdrive/host/ecu): the firmware on the emulated board, its
# CAN controller on a caller's wire, the wheel and IMU driven from the vehicle's frames (docs/hil.md).
add_library(cpsdrive_host_ecu STATIC src/ecu/ecu_node.cpp)
target_include_directories(cpsdrive_host_ecu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_host_ecu PUBLIC cpsdrive_board_hosted_ecu cpsdrive_fw_messages PRIVATE cpsdrive_hls)
cpsdrive_warnings(cpsdrive_host_ecu)
# The UART, encoder and GPIO may be the Verilated RTL (`cpsdrive-ecu --rtl`) where the build has it.
if(TARGET cpsdrive_board_cosim)
  target_link_libraries(cpsdrive_host_ecu PRIVATE cpsdrive_board_cosim)
  target_compile_definitions(cpsdrive_host_ecu PRIVATE CPSDRIVE_WITH_RTL=1)
else()
  target_compile_definitions(cpsdrive_host_ecu PRIVATE CPSDRIVE_WITH_RTL=0)
endif()

# The HIL gateway (include/cpsdrive/host/hil): the step's frames, the ECU's answer, the lockstep
# session and its two links, SocketCAN (the ECU is cpsdrive-ecu) and in-process (the ECU runs here).
add_library(cpsdrive_host_hil STATIC src/hil/step_frames.cpp src/hil/actuation.cpp src/hil/hil_session.cpp
  src/hil/socketcan_link.cpp src/hil/inproc_link.cpp src/hil/ecu_child.cpp
  src/hil/raw_step_ping_pong.cpp)
target_include_directories(cpsdrive_host_hil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cpsdrive_host_hil PUBLIC cpsdrive_host_can cpsdrive_host_can_board cpsdrive_host_ecu cpsdrive_sim_env cpsdrive_base)
cpsdrive_warnings(cpsdrive_host_hil)
target_link_libraries(cpsdrive PRIVATE cpsdrive_host_hil)
target_compile_definitions(cpsdrive PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `cpsdrive-ecu`: the ECU board as a process of its own on SocketCAN (ecu/, docs/hil.md). Built beside
# `cpsdrive`, which starts it for `cpsdrive hil`.
add_executable(cpsdrive-ecu ecu/main.cpp ecu/ecu_process.cpp ecu/uart_outputs.cpp)
target_link_libraries(cpsdrive-ecu PRIVATE cpsdrive_host_ecu cpsdrive_host_can cpsdrive_host_monitor cpsdrive_host_cli_args
  cpsdrive_base)
target_compile_definitions(cpsdrive-ecu PRIVATE
  CPSDRIVE_DEFAULT_WEIGHTS="${CMAKE_CURRENT_SOURCE_DIR}/weights/default16.img")
cpsdrive_warnings(cpsdrive-ecu)
add_dependencies(cpsdrive cpsdrive-ecu)
