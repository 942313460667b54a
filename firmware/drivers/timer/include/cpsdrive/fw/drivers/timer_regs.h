// cpsdrive::fw the AXI Timer's register offsets and TCSR bits (Xilinx PG079, AXI Timer v2.0: two
// 32-bit timer/counters). Shared by the portable driver and the board's model, so both spell the
// product guide's names once; the model's own tests check them against the guide's literal offsets.
// Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets
inline constexpr uint32_t timer_reg_tcsr0 = 0x00;  // control/status, counter 0
inline constexpr uint32_t timer_reg_tlr0 = 0x04;   // load, counter 0
inline constexpr uint32_t timer_reg_tcr0 = 0x08;   // counter value, counter 0 (R)
inline constexpr uint32_t timer_reg_tcsr1 = 0x10;  // the same three for counter 1
inline constexpr uint32_t timer_reg_tlr1 = 0x14;
inline constexpr uint32_t timer_reg_tcr1 = 0x18;
// The register block of counter n starts at n * timer_counter_stride.
inline constexpr uint32_t timer_counter_stride = 0x10;

// ---------------------------------------------------------------- TCSR bits
inline constexpr uint32_t timer_tcsr_mdt = 1u << 0;     // mode: 0 generate, 1 capture
inline constexpr uint32_t timer_tcsr_udt = 1u << 1;     // 1: count down
inline constexpr uint32_t timer_tcsr_gent = 1u << 2;    // enable the GenerateOut signal
inline constexpr uint32_t timer_tcsr_capt = 1u << 3;    // enable the capture trigger
inline constexpr uint32_t timer_tcsr_arht = 1u << 4;    // generate: reload at rollover (0: hold)
inline constexpr uint32_t timer_tcsr_load = 1u << 5;    // hold the counter at TLR while set
inline constexpr uint32_t timer_tcsr_enit = 1u << 6;    // TINT drives the interrupt output
inline constexpr uint32_t timer_tcsr_ent = 1u << 7;     // counter runs
inline constexpr uint32_t timer_tcsr_tint = 1u << 8;    // rollover happened; write 1 to clear
inline constexpr uint32_t timer_tcsr_pwma = 1u << 9;    // PWM mode
inline constexpr uint32_t timer_tcsr_enall = 1u << 10;  // writing 1 sets ENT of both counters
inline constexpr uint32_t timer_tcsr_casc = 1u << 11;   // 64-bit cascade (TCSR0 only)

// Generate mode, auto reload: one period is TLR + 2 cycles counting down, 0xFFFFFFFF - TLR + 2
// counting up (PG079). The TLR for a down-counting period of `cycles` (>= 2).
inline constexpr uint32_t timer_tlr_for_down_period(uint32_t cycles) {
  return cycles - 2u;
}

}  // namespace cpsdrive::fw
