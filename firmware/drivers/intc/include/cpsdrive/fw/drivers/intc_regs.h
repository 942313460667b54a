// cpsdrive::fw the AXI Interrupt Controller's register offsets and bit names (Xilinx PG099, AXI INTC
// v4.1, normal interrupt mode). Shared by the portable driver and the board's model, so both spell the
// product guide's names once; the model's own tests check them against the guide's literal offsets.
// Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets (32-bit registers)
inline constexpr uint32_t intc_reg_isr = 0x00;  // interrupt status: latched requests (R; W only before HIE)
inline constexpr uint32_t intc_reg_ipr = 0x04;  // interrupt pending = ISR & IER (R)
inline constexpr uint32_t intc_reg_ier = 0x08;  // interrupt enable (R/W)
inline constexpr uint32_t intc_reg_iar = 0x0C;  // interrupt acknowledge: write 1 clears the ISR bit (W)
inline constexpr uint32_t intc_reg_sie = 0x10;  // set interrupt enables: write 1 sets the IER bit (W)
inline constexpr uint32_t intc_reg_cie = 0x14;  // clear interrupt enables: write 1 clears the IER bit (W)
inline constexpr uint32_t intc_reg_ivr = 0x18;  // interrupt vector: lowest pending enabled input (R)
inline constexpr uint32_t intc_reg_mer = 0x1C;  // master enable (R/W)

// ---------------------------------------------------------------- MER
inline constexpr uint32_t intc_mer_me = 1u << 0;   // master enable of the irq output
inline constexpr uint32_t intc_mer_hie = 1u << 1;  // hardware interrupt enable: write-once until reset

// IVR when no enabled interrupt is pending.
inline constexpr uint32_t intc_ivr_none = 0xFFFFFFFFu;

}  // namespace cpsdrive::fw
