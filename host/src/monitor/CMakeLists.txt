# host monitor (headers: host/include/cpsdrive/host/monitor/, sources here): the ECU's UART telemetry on
# the monitoring machine, behind `cpsdrive monitor` (docs/monitor.md). The firmware's own record
# decoder (fw/app/telemetry.h), the input (a pty, a serial port, a log file, followed or not), the dead
# reckoning and run figures, the CSV written as records arrive, the trajectory PNG (sim/'s raster and
# PNG writer), the live status line and the summary.
set(cpsdrive_host_include ${PROJECT_SOURCE_DIR}/host/include)

add_library(cpsdrive_host_monitor STATIC telemetry_log.cpp run_tracker.cpp record_format.cpp byte_source.cpp
  part_file.cpp csv_log.cpp trajectory_png.cpp live_display.cpp summary.cpp stop_signals.cpp monitor_run.cpp)
target_include_directories(cpsdrive_host_monitor PUBLIC ${cpsdrive_host_include})
target_link_libraries(cpsdrive_host_monitor PUBLIC cpsdrive_fw_app_core cpsdrive_fw_messages cpsdrive_sim_render
  nlohmann_json::nlohmann_json cpsdrive_base)
cpsdrive_warnings(cpsdrive_host_monitor)
