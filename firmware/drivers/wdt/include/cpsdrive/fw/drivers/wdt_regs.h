// cpsdrive::fw the AXI Timebase Watchdog Timer's registers in legacy (non-window) mode (Xilinx PG128,
// AXI Timebase WDT v3.0). Bit positions as the core and Linux's of_xilinx_wdt.c define them. Shared by
// the portable driver and the board's model; the model's own tests check them against literal
// values. Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets
inline constexpr uint32_t wdt_reg_twcsr0 = 0x00;  // control/status 0
inline constexpr uint32_t wdt_reg_twcsr1 = 0x04;  // control/status 1 (write-only: reads 0)
inline constexpr uint32_t wdt_reg_tbr = 0x08;     // the 32-bit free-running timebase (R)

// ---------------------------------------------------------------- TWCSR0
inline constexpr uint32_t wdt_twcsr0_ewdt2 = 1u << 0;  // EWDT2 as TWCSR1 set it (read-only here)
inline constexpr uint32_t wdt_twcsr0_ewdt1 = 1u << 1;  // enable 1 (R/W)
inline constexpr uint32_t wdt_twcsr0_wds = 1u << 2;    // watchdog state: first expiry seen; write 1 clears
inline constexpr uint32_t wdt_twcsr0_wrs = 1u << 3;    // a watchdog reset happened; write 1 clears
// TWCSR0 bits 31:4 read the timebase's bits 31:4 (so read-modify-write must mask them off).
inline constexpr uint32_t wdt_twcsr0_status_mask = 0xFu;

// ---------------------------------------------------------------- TWCSR1
inline constexpr uint32_t wdt_twcsr1_ewdt2 = 1u << 0;  // enable 2 (W)

}  // namespace cpsdrive::fw
