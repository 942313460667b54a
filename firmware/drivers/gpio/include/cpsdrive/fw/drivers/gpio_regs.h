// cpsdrive::fw the AXI GPIO's register offsets and bits (Xilinx PG144, AXI GPIO v2.0, dual channel
// with interrupt). Shared by the portable driver and the board's model; the model's own tests check
// them against the guide's literal offsets. Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets
inline constexpr uint32_t gpio_reg_data = 0x000;   // channel 1 data
inline constexpr uint32_t gpio_reg_tri = 0x004;    // channel 1 direction: 1 = input (3-state)
inline constexpr uint32_t gpio_reg_data2 = 0x008;  // channel 2 data
inline constexpr uint32_t gpio_reg_tri2 = 0x00C;   // channel 2 direction
inline constexpr uint32_t gpio_reg_gier = 0x11C;   // global interrupt enable
inline constexpr uint32_t gpio_reg_ip_isr =
    0x120;  // interrupt status: toggle on write (write 1 clears a set bit)
inline constexpr uint32_t gpio_reg_ip_ier = 0x128;  // interrupt enable

// ---------------------------------------------------------------- bits
inline constexpr uint32_t gpio_gier_enable = 1u << 31;
inline constexpr uint32_t gpio_int_ch1 = 1u << 0;  // an input of channel 1 changed
inline constexpr uint32_t gpio_int_ch2 = 1u << 1;  // an input of channel 2 changed

}  // namespace cpsdrive::fw
