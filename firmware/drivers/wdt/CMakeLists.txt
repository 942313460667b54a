# firmware/drivers/wdt: the AXI Timebase WDT driver, legacy mode (portable part wdt; the rv32 images
# compile the same source): boot-time reset cause, two-register start and stop, kick, first-stage
# interrupt. wdt_regs.h also names the registers for the board's model.
cpsdrive_fw_part(wdt SOURCES wdt.cpp)
