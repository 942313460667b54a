// cpsdrive::fw::board the emulated FPGA board's memory map, interrupt lines and clocks: the one
// place where the firmware, the board's models and the rv32 linker script agree on addresses.
//
// The design is a Xilinx-style fabric around a RISC-V soft core: AXI IP with its documented register
// maps (AXI UART 16550, AXI Timer, AXI Timebase WDT, AXI INTC, AXI GPIO), an SJA1000-compatible CAN
// controller (the OpenCores CAN core is one), the project's own quadrature encoder interface and IMU
// block, and the Vitis HLS DDQN accelerator with its AXI-lite control block and BRAM buffers.
// docs/firmware.md draws the map. Freestanding.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw::board {

// ---------------------------------------------------------------- clocks
inline constexpr uint32_t cpu_hz = 100000000u;    // soft core and AXI-lite fabric: 100 MHz
inline constexpr uint32_t accel_hz = 200000000u;  // the accelerator's clock (hls fpga_estimate)
inline constexpr uint32_t can_hz = 16000000u;     // SJA1000 oscillator (its datasheet's 16 MHz)
inline constexpr uint32_t uart_hz = 100000000u;   // 16550 reference clock = AXI clock

// ---------------------------------------------------------------- memory (the rv32 image)
inline constexpr uint32_t rom_base = 0x80000000u;  // code and constants (block RAM, read-only)
inline constexpr uint32_t rom_size = 32u * 1024u;  // the firmware's text budget
inline constexpr uint32_t ram_base = 0x80100000u;  // data, bss, stack
inline constexpr uint32_t ram_size = 16u * 1024u;  // the firmware's RAM budget
// Weight image store (QSPI flash, memory-mapped read-only): the accelerator loads its network
// from here over its AXI master port at boot. Not part of the firmware's budget.
inline constexpr uint32_t weights_flash_base = 0x90000000u;
inline constexpr uint32_t weights_flash_size = 64u * 1024u;

// ---------------------------------------------------------------- peripherals
// AXI UART 16550: registers from base + 0x1000, 4-byte stride, 32-bit accesses.
inline constexpr uint32_t uart_base = 0x40600000u;
inline constexpr uint32_t uart_reg_offset = 0x1000u;
inline constexpr uint8_t uart_reg_shift = 2;
inline constexpr uint32_t uart_window = 0x10000u;
// SJA1000 PeliCAN: 128 byte registers, 4-byte stride, 32-bit accesses.
inline constexpr uint32_t can_base = 0x40700000u;
inline constexpr uint8_t can_reg_shift = 2;
inline constexpr uint32_t can_window = 0x1000u;
inline constexpr uint32_t gpio_base = 0x40000000u;   // AXI GPIO: ch 1 = LEDs (out), ch 2 = switches (in)
inline constexpr uint32_t wdt_base = 0x41A00000u;    // AXI Timebase WDT
inline constexpr uint32_t timer_base = 0x41C00000u;  // AXI Timer (2 counters)
inline constexpr uint32_t intc_base = 0x41200000u;   // AXI INTC
inline constexpr uint32_t qei_base = 0x44A00000u;    // quadrature encoder interface
inline constexpr uint32_t imu_base = 0x44A10000u;    // IMU register block
inline constexpr uint32_t periph_window = 0x10000u;  // the window of each AXI-lite peripheral above

// The DDQN accelerator (Vitis HLS ddqn_top): AXI-lite control block, and one AXI BRAM controller
// window per BRAM port of the kernel, in the kernel's argument order.
inline constexpr uint32_t accel_ctrl_base = 0x44A20000u;
inline constexpr uint32_t accel_ctrl_window = 0x10000u;
inline constexpr uint32_t accel_bram_base = 0xC0000000u;
inline constexpr uint32_t accel_bram_stride = 0x4000u;  // state, next_state, action, reward, done, expert
inline constexpr uint32_t accel_bram_state = accel_bram_base + 0 * accel_bram_stride;
inline constexpr uint32_t accel_bram_next_state = accel_bram_base + 1 * accel_bram_stride;
inline constexpr uint32_t accel_bram_action = accel_bram_base + 2 * accel_bram_stride;
inline constexpr uint32_t accel_bram_reward = accel_bram_base + 3 * accel_bram_stride;
inline constexpr uint32_t accel_bram_done = accel_bram_base + 4 * accel_bram_stride;
inline constexpr uint32_t accel_bram_expert = accel_bram_base + 5 * accel_bram_stride;

// ---------------------------------------------------------------- interrupt lines (AXI INTC inputs)
// Lower number = higher priority in the INTC's ordered dispatch.
enum irq : uint8_t {
  irq_can = 0,
  irq_accel = 1,
  irq_timer = 2,
  irq_uart = 3,
  irq_qei = 4,
  irq_gpio = 5,  // reset switch
  irq_wdt = 6,   // watchdog first stage (last chance before the reset)
  irq_imu = 7,   // IMU data ready
  irq_count = 8
};

}  // namespace cpsdrive::fw::board
