# The monitor (label monitor): host/monitor's decoding of the ECU's UART telemetry on logs of the hosted
# firmware and of the firmware's encoder, damaged on purpose; its outputs (CSV, .part protocol, PNG,
# status line); and `cpsdrive monitor` as a program: the damaged log with --csv/--png/--json, exit codes,
# a live pseudo-terminal, a followed log stopped by SIGINT (docs/monitor.md).
cpsdrive_add_catch_test(test_host_monitor LABEL monitor
  SOURCES test_telemetry_log.cpp test_monitor_outputs.cpp
  LIBS cpsdrive_host_monitor cpsdrive_board_hosted_ecu cpsdrive_fw_messages cpsdrive_hls)
target_compile_definitions(test_host_monitor PRIVATE CPSDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

cpsdrive_add_catch_test(test_host_monitor_cli LABEL monitor
  SOURCES test_monitor_cli.cpp ${PROJECT_SOURCE_DIR}/tests/host/cli/run_program.cpp
  LIBS cpsdrive_fw_app_core nlohmann_json::nlohmann_json)
target_compile_definitions(test_host_monitor_cli PRIVATE CPSDRIVE_EXE="$<TARGET_FILE:cpsdrive>")
add_dependencies(test_host_monitor_cli cpsdrive)  # the test runs the program: build it first
