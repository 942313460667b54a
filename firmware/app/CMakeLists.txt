# firmware/app: the control application. app_core: the control logic (ecu_core: step assembly,
# accelerator, safety monitor, state machine, periodic frames), the integer observation, the safety
# monitor and the UART telemetry record, portable and independent of the drivers. app: ecu_app, the
# logic wired to every driver of the board (the firmware the ECU runs, hosted or rv32).
cpsdrive_fw_part(app_core SOURCES observation.cpp safety_monitor.cpp telemetry.cpp ecu_core.cpp
                 DEPENDS cpsdrive_fw_can)
cpsdrive_fw_part(app SOURCES ecu_app.cpp
                 DEPENDS cpsdrive_fw_app_core cpsdrive_fw_intc cpsdrive_fw_timer cpsdrive_fw_wdt cpsdrive_fw_gpio
                         cpsdrive_fw_uart16550 cpsdrive_fw_sja1000 cpsdrive_fw_qei cpsdrive_fw_imu cpsdrive_fw_accel)
