# firmware/rv32: the bare-metal rv32imc images of the soft microcontroller, built from the same
# portable sources as the hosted build (docs/firmware-rv32.md). start.S and board.ld serve every
# image, on the ECU board and on QEMU virt alike; cmake/CpsdriveRv32.cmake builds, budgets and
# checks them (rv32_link.cmake). tests/firmware/rv32 runs them on QEMU.
include(CpsdriveRv32)

# The 16550 driver, unchanged, interrupt-driven on QEMU virt's UART and PLIC (tests/firmware/rv32).
cpsdrive_add_rv32_image(qemu_uart_selftest PARTS uart16550 SOURCES qemu_uart_selftest.cpp)
# start.S's trap convention: exception causes and addresses, mepc moved by fw_trap, registers kept.
cpsdrive_add_rv32_image(qemu_trap_selftest SOURCES qemu_trap_selftest.cpp)
# The ECU firmware: the control application on every driver of the board, within the soft core's
# budgets (text <= 32 KiB, RAM <= 16 KiB). tests/firmware/rv32 runs it on the board's rv32 model.
cpsdrive_add_rv32_image(ecu_firmware
  PARTS app app_core can intc timer wdt gpio uart16550 sja1000 qei imu accel
  SOURCES ecu_main.cpp)
