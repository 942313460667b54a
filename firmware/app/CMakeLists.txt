# firmware/app: the control application. ecu_core (the control logic: step assembly, accelerator,
# safety monitor, state machine, periodic frames), the integer observation, the safety monitor and the
# UART telemetry record: portable and independent of the drivers. ecu_app wires them to the drivers.
cpsdrive_fw_part(app_core SOURCES observation.cpp safety_monitor.cpp telemetry.cpp ecu_core.cpp
                 DEPENDS cpsdrive_fw_can)
