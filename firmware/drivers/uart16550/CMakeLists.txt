# firmware/drivers/uart16550: the interrupt-driven 16550 UART driver (portable part uart16550; the
# rv32 images compile the same source). uart16550_regs.h also names the registers for the board's model.
cpsdrive_fw_part(uart16550 SOURCES uart16550.cpp)
