# Tests of the CAN controller (label firmware): the SJA1000 model alone against its datasheet, the
# driver running on the model through the hosted processor, the bridge between the model and a host
# bus (two boards on an in-process bus), and the driver compiled for the soft MCU.
cpsdrive_add_catch_test(test_sja1000_model LABEL firmware
  SOURCES test_model_registers.cpp test_model_rx.cpp test_model_tx.cpp test_model_errors.cpp
  LIBS cpsdrive_board_sja1000)
cpsdrive_add_catch_test(test_sja1000_driver LABEL firmware SOURCES test_sja1000_driver.cpp
  LIBS cpsdrive_fw_sja1000 cpsdrive_board_sja1000)

# The bridge (host/src/can, library cpsdrive_host_can_board).
cpsdrive_add_catch_test(test_board_can_bridge LABEL firmware SOURCES test_board_can_bridge.cpp
  LIBS cpsdrive_host_can_board cpsdrive_fw_sja1000 cpsdrive_board_sja1000)

# The same driver sources for the soft MCU: they compile and need no soft-float routine.
cpsdrive_fw_parts_build_for_rv32(sja1000_driver_builds_for_rv32 PARTS sja1000)
