# firmware/drivers/sja1000: the interrupt-driven SJA1000 (PeliCAN) CAN driver (portable part sja1000;
# the rv32 images compile the same sources). The frame type comes from firmware/include.
cpsdrive_fw_part(sja1000 SOURCES sja1000.cpp sja1000_isr.cpp EXTRA_INCLUDES ${PROJECT_SOURCE_DIR}/firmware/include)
