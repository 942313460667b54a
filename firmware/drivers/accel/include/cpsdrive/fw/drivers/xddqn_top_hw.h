// cpsdrive::fw the DDQN accelerator's AXI4-Lite register map (bundle "control" of hls/src/ddqn_top.cpp),
// laid out by the rules Vitis HLS applies when it generates x<top>_hw.h for an ap_ctrl_hs block:
//
//   0x00 control: ap_start b0 (R/W, cleared by the core when it accepts a start unless auto_restart),
//        ap_done b1 (R, clear on read), ap_idle b2 (R), ap_ready b3 (R, clear on read),
//        auto_restart b7 (R/W), interrupt b9 (R: the interrupt output)
//   0x04 GIE (b0)   0x08 IER (b0 ap_done, b1 ap_ready)   0x0C ISR (same bits, toggle on write)
//   then every s_axilite argument in declaration order from 0x10: an input of <= 32 bits takes a data
//   word and a reserved word; an output scalar takes its data word(s) and a control word whose bit 0
//   is <name>_ap_vld (clear on read); 33..64-bit values take two data words; the m_axi pointer's
//   offset register is one data word (m_axi_addr64=false in run_hls.tcl) plus a reserved word; the
//   s_axilite array q_out is a memory placed after the registers at an offset aligned to its size
//   rounded up to a power of two.
//
// Vitis is not available on the project's machines, so these offsets follow the rules above, not a
// generated file: after `vitis_hls -f hls/vitis/run_hls.tcl`, compare them with the exported
// drivers/ddqn_top_v1_0/src/xddqn_top_hw.h (docs/firmware.md, "Accelerator"). Fixed-point arguments
// are their raw bits (hls/include/cpsdrive/hls/qnet_config.hpp has the formats). Freestanding.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// Control block.
inline constexpr uint32_t xddqn_ctrl = 0x00;
inline constexpr uint32_t xddqn_gie = 0x04;
inline constexpr uint32_t xddqn_ier = 0x08;
inline constexpr uint32_t xddqn_isr = 0x0C;
inline constexpr uint32_t xddqn_ctrl_ap_start = 1u << 0;
inline constexpr uint32_t xddqn_ctrl_ap_done = 1u << 1;
inline constexpr uint32_t xddqn_ctrl_ap_idle = 1u << 2;
inline constexpr uint32_t xddqn_ctrl_ap_ready = 1u << 3;
inline constexpr uint32_t xddqn_ctrl_auto_restart = 1u << 7;
inline constexpr uint32_t xddqn_ctrl_interrupt = 1u << 9;
inline constexpr uint32_t xddqn_irq_ap_done = 1u << 0;
inline constexpr uint32_t xddqn_irq_ap_ready = 1u << 1;

// Scalar inputs (data words; the word after each is reserved).
inline constexpr uint32_t xddqn_op = 0x10;
inline constexpr uint32_t xddqn_batch_size = 0x18;
inline constexpr uint32_t xddqn_lr = 0x20;  // hyper_t = fixed<32,2> raw bits
inline constexpr uint32_t xddqn_momentum = 0x28;
inline constexpr uint32_t xddqn_gamma = 0x30;
inline constexpr uint32_t xddqn_phi = 0x38;
inline constexpr uint32_t xddqn_margin = 0x40;
inline constexpr uint32_t xddqn_margin_weight = 0x48;
inline constexpr uint32_t xddqn_weight_image = 0x50;  // bus address of the weight image (m_axi gmem)
inline constexpr uint32_t xddqn_weight_words = 0x58;

// Scalar outputs: data, then control (bit 0 = ap_vld, clear on read).
inline constexpr uint32_t xddqn_action_out = 0x60;
inline constexpr uint32_t xddqn_action_out_ctrl = 0x64;
inline constexpr uint32_t xddqn_status_out = 0x68;
inline constexpr uint32_t xddqn_status_out_ctrl = 0x6C;
inline constexpr uint32_t xddqn_loss_out_lo = 0x70;  // loss_t = fixed<40,16>: bits 31..0
inline constexpr uint32_t xddqn_loss_out_hi = 0x74;  // bits 39..32
inline constexpr uint32_t xddqn_loss_out_ctrl = 0x78;
inline constexpr uint32_t xddqn_margin_loss_out_lo = 0x7C;
inline constexpr uint32_t xddqn_margin_loss_out_hi = 0x80;
inline constexpr uint32_t xddqn_margin_loss_out_ctrl = 0x84;
inline constexpr uint32_t xddqn_used_out = 0x88;
inline constexpr uint32_t xddqn_used_out_ctrl = 0x8C;
inline constexpr uint32_t xddqn_ap_vld = 1u << 0;

// Memory: q_out[9] of q_t = fixed<32,12> raw bits, in 0x100..0x13F (9 words used).
inline constexpr uint32_t xddqn_q_out_base = 0x100;
inline constexpr uint32_t xddqn_q_out_high = 0x13F;
inline constexpr uint32_t xddqn_q_out_words = 9;

// The BRAM ports (one AXI BRAM controller window each, fw::board::accel_bram_*): state and next_state
// hold in_t = fixed<16,6> raw bits as 16-bit little-endian elements, row-major [batch][input];
// action as 32-bit words, reward as 32-bit words holding reward_t = fixed<24,10> raw bits sign-extended,
// done and expert as bytes.
inline constexpr uint32_t xddqn_state_element_bytes = 2;
inline constexpr uint32_t xddqn_in_frac_bits = 10;  // in_t: 16 bits, 6 integer bits
inline constexpr uint32_t xddqn_q_frac_bits = 20;   // q_t: 32 bits, 12 integer bits

}  // namespace cpsdrive::fw
