# firmware/drivers/gpio: the AXI GPIO driver (portable part gpio; the rv32 images compile the same
# source): LEDs on channel 1, switches on channel 2, reset-switch presses as events. gpio_regs.h also
# names the registers for the board's model.
cpsdrive_fw_part(gpio SOURCES gpio.cpp)
