// cpsdrive::fw the quadrature encoder interface's register map (the project's own AXI-lite IP,
// docs/firmware-qei-imu.md). Modelled on the quadrature decoder of a microcontroller timer in
// encoder mode (STM32 TIMx: x2 / x4 counting, direction bit, input sampling clock) and on TI's
// eQEP (position counter reset on index, index latch, unit-time velocity capture, phase error
// flag). 32-bit registers at 4-byte offsets from fw::board::qei_base. Shared by the portable
// driver and the board's model, so both spell the map once. Freestanding: C headers only.
//
// Units: a "tick" is one quadrature edge (a change of A or of B), i.e. one count in x4 mode; an
// encoder with L lines per revolution gives 4 L ticks per revolution (the vehicle's: 256 lines,
// 1024 ticks, SENSOR_ENCODER_IMU.encoder_count). COUNT, INDEX_LATCH and VELOCITY are in "counts"
// of the configured mode: ticks in x4, ticks / 2 in x2, ticks / 4 (= lines) in x1.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets
inline constexpr uint32_t qei_reg_ctrl = 0x00;            // control (rw)
inline constexpr uint32_t qei_reg_status = 0x04;          // flags (write 1 to clear) and direction (ro)
inline constexpr uint32_t qei_reg_count = 0x08;           // position count, signed, wraps (rw)
inline constexpr uint32_t qei_reg_index_count = 0x0C;     // revolutions, signed: +1 forward, -1 backward (ro)
inline constexpr uint32_t qei_reg_index_latch = 0x10;     // COUNT at the last index event (ro)
inline constexpr uint32_t qei_reg_capture_period = 0x14;  // capture period in CPU cycles, 0 = off (rw)
inline constexpr uint32_t qei_reg_velocity = 0x18;        // COUNT change over the last capture period (ro)
inline constexpr uint32_t qei_window = 0x20;              // bytes the block decodes

// ---------------------------------------------------------------- CTRL
inline constexpr uint32_t qei_ctrl_en = 1u << 0;  // decoder on (off: edges ignored, capture stopped)
inline constexpr uint32_t qei_ctrl_mode_shift = 1;
inline constexpr uint32_t qei_ctrl_mode_mask = 3u << qei_ctrl_mode_shift;
inline constexpr uint32_t qei_ctrl_mode_x4 = 0u << qei_ctrl_mode_shift;  // every edge of A and B (reset)
inline constexpr uint32_t qei_ctrl_mode_x2 = 1u << qei_ctrl_mode_shift;  // both edges of A
inline constexpr uint32_t qei_ctrl_mode_x1 = 2u << qei_ctrl_mode_shift;  // A rising forward, falling backward
// Value 3 is reserved: it reads back as written and counts as x4.
inline constexpr uint32_t qei_ctrl_rst = 1u << 3;  // write 1: COUNT, INDEX_COUNT, INDEX_LATCH, VELOCITY = 0
                                                   // and the capture period restarts; reads 0
inline constexpr uint32_t qei_ctrl_idxrst = 1u << 4;  // the index re-zeroes COUNT (eQEP's reset on index)
inline constexpr uint32_t qei_ctrl_ie_shift = 8;      // interrupt enable of STATUS flag f is f << 8
inline constexpr uint32_t qei_ctrl_ie_idx = 1u << 8;
inline constexpr uint32_t qei_ctrl_ie_cap = 1u << 9;
inline constexpr uint32_t qei_ctrl_ie_phe = 1u << 10;
// The decoder samples A, B and the index every 2^SDIV cycles (STM32's sampling clock divider):
// a wheel faster than one edge per sample loses counts and raises phase errors.
inline constexpr uint32_t qei_ctrl_sdiv_shift = 12;
inline constexpr uint32_t qei_ctrl_sdiv_mask = 0xFu << qei_ctrl_sdiv_shift;
inline constexpr uint32_t qei_ctrl_writable = qei_ctrl_en | qei_ctrl_mode_mask | qei_ctrl_idxrst |
                                              qei_ctrl_ie_idx | qei_ctrl_ie_cap | qei_ctrl_ie_phe |
                                              qei_ctrl_sdiv_mask;

// ---------------------------------------------------------------- STATUS
inline constexpr uint32_t qei_status_idx = 1u << 0;  // an index event (one revolution, either way)
inline constexpr uint32_t qei_status_cap = 1u << 1;  // a capture period ended (VELOCITY latched)
inline constexpr uint32_t qei_status_phe = 1u << 2;  // phase error: A and B changed in one sample
inline constexpr uint32_t qei_status_flags = qei_status_idx | qei_status_cap | qei_status_phe;
inline constexpr uint32_t qei_status_dir = 1u << 8;  // read-only: last counted edge was forward

}  // namespace cpsdrive::fw
