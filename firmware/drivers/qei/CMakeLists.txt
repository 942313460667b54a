# firmware/drivers/qei: the quadrature encoder interface driver and its wheel arithmetic (portable
# part qei; the rv32 images compile the same sources). qei_regs.h also names the registers for the
# board's model.
cpsdrive_fw_part(qei SOURCES qei.cpp qei_units.cpp)
