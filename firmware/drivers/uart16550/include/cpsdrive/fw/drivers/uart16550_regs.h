// cpsdrive::fw the 16550 UART's register indices and bit names (National/TI PC16550D; Xilinx's AXI
// UART 16550, PG143, has the same map). An index n sits at byte offset n << stride shift from the
// register base (hal::reg8_window). Shared by the portable driver and the board's model, so both
// spell the datasheet's names once. Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register indices
// Index 0 and 1 are the divisor latch (DLL, DLM) while LCR.DLAB is set.
inline constexpr unsigned uart16550_reg_rbr = 0;  // receiver buffer (read)
inline constexpr unsigned uart16550_reg_thr = 0;  // transmitter holding (write)
inline constexpr unsigned uart16550_reg_dll = 0;  // divisor latch low (DLAB = 1)
inline constexpr unsigned uart16550_reg_ier = 1;  // interrupt enable
inline constexpr unsigned uart16550_reg_dlm = 1;  // divisor latch high (DLAB = 1)
inline constexpr unsigned uart16550_reg_iir = 2;  // interrupt identification (read)
inline constexpr unsigned uart16550_reg_fcr = 2;  // FIFO control (write)
inline constexpr unsigned uart16550_reg_lcr = 3;  // line control
inline constexpr unsigned uart16550_reg_mcr = 4;  // modem control
inline constexpr unsigned uart16550_reg_lsr = 5;  // line status
inline constexpr unsigned uart16550_reg_msr = 6;  // modem status
inline constexpr unsigned uart16550_reg_scr = 7;  // scratch
inline constexpr unsigned uart16550_reg_count = 8;

// ---------------------------------------------------------------- IER
inline constexpr uint8_t uart16550_ier_erbfi = 0x01;  // received data available (and character timeout)
inline constexpr uint8_t uart16550_ier_etbei = 0x02;  // transmitter holding register empty
inline constexpr uint8_t uart16550_ier_elsi = 0x04;   // receiver line status
inline constexpr uint8_t uart16550_ier_edssi = 0x08;  // modem status

// ---------------------------------------------------------------- IIR
inline constexpr uint8_t uart16550_iir_no_int = 0x01;    // bit 0 is 1 when nothing is pending
inline constexpr uint8_t uart16550_iir_id_mask = 0x0E;   // the pending source, highest priority first:
inline constexpr uint8_t uart16550_iir_rls = 0x06;       //   receiver line status (read LSR)
inline constexpr uint8_t uart16550_iir_rda = 0x04;       //   received data available (FIFO >= trigger)
inline constexpr uint8_t uart16550_iir_cti = 0x0C;       //   character timeout (read RBR)
inline constexpr uint8_t uart16550_iir_thre = 0x02;      //   THR empty (read IIR or write THR)
inline constexpr uint8_t uart16550_iir_msr = 0x00;       //   modem status (read MSR)
inline constexpr uint8_t uart16550_iir_fifos_on = 0xC0;  // bits 7:6 = 11 when FCR0 is set

// ---------------------------------------------------------------- FCR
inline constexpr uint8_t uart16550_fcr_enable = 0x01;
inline constexpr uint8_t uart16550_fcr_rx_reset = 0x02;
inline constexpr uint8_t uart16550_fcr_tx_reset = 0x04;
inline constexpr uint8_t uart16550_fcr_dma_mode = 0x08;
inline constexpr uint8_t uart16550_fcr_trigger_mask = 0xC0;
inline constexpr uint8_t uart16550_fcr_trigger_1 = 0x00;
inline constexpr uint8_t uart16550_fcr_trigger_4 = 0x40;
inline constexpr uint8_t uart16550_fcr_trigger_8 = 0x80;
inline constexpr uint8_t uart16550_fcr_trigger_14 = 0xC0;

// ---------------------------------------------------------------- LCR
inline constexpr uint8_t uart16550_lcr_wls_mask = 0x03;  // word length - 5
inline constexpr uint8_t uart16550_lcr_wls_8 = 0x03;
inline constexpr uint8_t uart16550_lcr_stb = 0x04;  // 2 stop bits (1.5 with 5-bit words)
inline constexpr uint8_t uart16550_lcr_pen = 0x08;  // parity enable
inline constexpr uint8_t uart16550_lcr_eps = 0x10;  // even parity
inline constexpr uint8_t uart16550_lcr_stick = 0x20;
inline constexpr uint8_t uart16550_lcr_break = 0x40;
inline constexpr uint8_t uart16550_lcr_dlab = 0x80;

// ---------------------------------------------------------------- MCR
inline constexpr uint8_t uart16550_mcr_dtr = 0x01;
inline constexpr uint8_t uart16550_mcr_rts = 0x02;
inline constexpr uint8_t uart16550_mcr_out1 = 0x04;
inline constexpr uint8_t uart16550_mcr_out2 = 0x08;
inline constexpr uint8_t uart16550_mcr_loop = 0x10;

// ---------------------------------------------------------------- LSR
inline constexpr uint8_t uart16550_lsr_dr = 0x01;    // data ready
inline constexpr uint8_t uart16550_lsr_oe = 0x02;    // overrun error
inline constexpr uint8_t uart16550_lsr_pe = 0x04;    // parity error
inline constexpr uint8_t uart16550_lsr_fe = 0x08;    // framing error
inline constexpr uint8_t uart16550_lsr_bi = 0x10;    // break interrupt
inline constexpr uint8_t uart16550_lsr_thre = 0x20;  // THR (TX FIFO) empty
inline constexpr uint8_t uart16550_lsr_temt = 0x40;  // transmitter empty (FIFO and shift register)
inline constexpr uint8_t uart16550_lsr_rx_fifo_error = 0x80;
inline constexpr uint8_t uart16550_lsr_errors = 0x1E;  // OE | PE | FE | BI: what reading LSR clears

// ---------------------------------------------------------------- MSR
inline constexpr uint8_t uart16550_msr_dcts = 0x01;
inline constexpr uint8_t uart16550_msr_ddsr = 0x02;
inline constexpr uint8_t uart16550_msr_teri = 0x04;
inline constexpr uint8_t uart16550_msr_ddcd = 0x08;
inline constexpr uint8_t uart16550_msr_deltas = 0x0F;  // what reading MSR clears
inline constexpr uint8_t uart16550_msr_cts = 0x10;
inline constexpr uint8_t uart16550_msr_dsr = 0x20;
inline constexpr uint8_t uart16550_msr_ri = 0x40;
inline constexpr uint8_t uart16550_msr_dcd = 0x80;

// The FIFO depth of the 16550 (both directions).
inline constexpr unsigned uart16550_fifo_depth = 16;

}  // namespace cpsdrive::fw
