# firmware/drivers/intc: the AXI INTC driver (portable part intc; the rv32 images compile the same
# source): per-line handlers, ordered dispatch with acknowledge after the handler. intc_regs.h also
# names the registers for the board's model.
cpsdrive_fw_part(intc SOURCES intc.cpp)
