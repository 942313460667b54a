# firmware/drivers/timer: the AXI Timer driver (portable part timer; the rv32 images compile the same
# source): the periodic tick on counter 0, the free-running cycle counter on counter 1 and its 64-bit
# extension. timer_regs.h also names the registers for the board's model.
cpsdrive_fw_part(timer SOURCES timer.cpp)
