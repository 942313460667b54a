# The control application (label firmware): the ECU logic against scripted frame sequences, the integer
# observation and the safety monitor against the simulator's float definitions, the telemetry record.
cpsdrive_add_catch_test(test_fw_ecu_core LABEL firmware SOURCES test_ecu_core.cpp
                        LIBS cpsdrive_fw_app_core cpsdrive_fw_messages)
cpsdrive_add_catch_test(test_fw_observation_safety LABEL firmware SOURCES test_observation_safety.cpp
                        LIBS cpsdrive_fw_app_core cpsdrive_fw_messages cpsdrive_hls cpsdrive_sim)
