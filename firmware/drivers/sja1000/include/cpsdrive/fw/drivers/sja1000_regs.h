// cpsdrive::fw the SJA1000's PeliCAN registers (NXP/Philips SJA1000 datasheet, "PeliCAN address
// allocation"), as the driver names them. CAN addresses; the bus places them at base + (address <<
// reg_shift). Freestanding: C headers only.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw::sja1000_reg {

// CAN addresses
inline constexpr unsigned mod = 0;
inline constexpr unsigned cmr = 1;
inline constexpr unsigned sr = 2;
inline constexpr unsigned ir = 3;
inline constexpr unsigned ier = 4;
inline constexpr unsigned btr0 = 6;
inline constexpr unsigned btr1 = 7;
inline constexpr unsigned ocr = 8;
inline constexpr unsigned alc = 11;
inline constexpr unsigned ecc = 12;
inline constexpr unsigned ewlr = 13;
inline constexpr unsigned rxerr = 14;
inline constexpr unsigned txerr = 15;
inline constexpr unsigned frame_info = 16;  // operating mode: TX buffer (write) / RX buffer (read) from here
inline constexpr unsigned acr0 = 16;        // reset mode: acceptance code 0..3, then mask 0..3
inline constexpr unsigned amr0 = 20;
inline constexpr unsigned rmc = 29;
inline constexpr unsigned rbsa = 30;
inline constexpr unsigned cdr = 31;

// MOD
inline constexpr uint8_t mod_rm = 0x01;
inline constexpr uint8_t mod_lom = 0x02;
inline constexpr uint8_t mod_stm = 0x04;
inline constexpr uint8_t mod_afm = 0x08;  // single acceptance filter
inline constexpr uint8_t mod_sm = 0x10;

// CMR
inline constexpr uint8_t cmr_tr = 0x01;
inline constexpr uint8_t cmr_at = 0x02;
inline constexpr uint8_t cmr_rrb = 0x04;
inline constexpr uint8_t cmr_cdo = 0x08;
inline constexpr uint8_t cmr_srr = 0x10;

// SR
inline constexpr uint8_t sr_rbs = 0x01;
inline constexpr uint8_t sr_dos = 0x02;
inline constexpr uint8_t sr_tbs = 0x04;
inline constexpr uint8_t sr_tcs = 0x08;
inline constexpr uint8_t sr_rs = 0x10;
inline constexpr uint8_t sr_ts = 0x20;
inline constexpr uint8_t sr_es = 0x40;
inline constexpr uint8_t sr_bs = 0x80;

// IR / IER
inline constexpr uint8_t irq_ri = 0x01;
inline constexpr uint8_t irq_ti = 0x02;
inline constexpr uint8_t irq_ei = 0x04;
inline constexpr uint8_t irq_doi = 0x08;
inline constexpr uint8_t irq_wui = 0x10;
inline constexpr uint8_t irq_epi = 0x20;
inline constexpr uint8_t irq_ali = 0x40;
inline constexpr uint8_t irq_bei = 0x80;

// Frame information byte
inline constexpr uint8_t fi_ff = 0x80;  // extended frame
inline constexpr uint8_t fi_rtr = 0x40;
inline constexpr uint8_t fi_dlc = 0x0F;

// CDR
inline constexpr uint8_t cdr_pelican = 0x80;
inline constexpr uint8_t cdr_cbp = 0x40;        // comparator bypass: the transceiver drives RX0 directly
inline constexpr uint8_t cdr_clock_off = 0x08;  // CLKOUT unused on the board

// OCR: normal output mode, TX0 push-pull (the usual transceiver connection)
inline constexpr uint8_t ocr_normal_tx0_push_pull = 0x1A;

// Error-passive limit of the CAN fault confinement rules (either counter at 128 or more).
inline constexpr uint8_t error_passive_limit = 128;
inline constexpr uint8_t ewlr_default = 96;

}  // namespace cpsdrive::fw::sja1000_reg
