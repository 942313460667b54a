// cpsdrive::board the SJA1000's PeliCAN register bits, as the model uses them (private to the model:
// the driver has its own definitions, written from the same datasheet, so a wrong bit on one side
// shows up as a failing driver-on-model test instead of agreeing with itself).
#pragma once

#include <cstdint>

namespace cpsdrive::board::sja1000_bits {

// MOD (CAN address 0)
inline constexpr std::uint8_t mod_rm = 0x01;   // reset mode
inline constexpr std::uint8_t mod_lom = 0x02;  // listen only
inline constexpr std::uint8_t mod_stm = 0x04;  // self test (no acknowledge needed)
inline constexpr std::uint8_t mod_afm = 0x08;  // acceptance filter mode: 1 = single filter
inline constexpr std::uint8_t mod_sm = 0x10;   // sleep
inline constexpr std::uint8_t mod_reset_only = mod_lom | mod_stm | mod_afm;

// CMR (1)
inline constexpr std::uint8_t cmr_tr = 0x01;   // transmission request
inline constexpr std::uint8_t cmr_at = 0x02;   // abort transmission
inline constexpr std::uint8_t cmr_rrb = 0x04;  // release receive buffer
inline constexpr std::uint8_t cmr_cdo = 0x08;  // clear data overrun
inline constexpr std::uint8_t cmr_srr = 0x10;  // self reception request

// SR (2)
inline constexpr std::uint8_t sr_rbs = 0x01;  // receive buffer status: a frame is in the FIFO
inline constexpr std::uint8_t sr_dos = 0x02;  // data overrun
inline constexpr std::uint8_t sr_tbs = 0x04;  // transmit buffer released
inline constexpr std::uint8_t sr_tcs = 0x08;  // last requested transmission completed
inline constexpr std::uint8_t sr_rs = 0x10;   // receive status
inline constexpr std::uint8_t sr_ts = 0x20;   // transmit status
inline constexpr std::uint8_t sr_es = 0x40;   // error status: a counter at or above EWLR
inline constexpr std::uint8_t sr_bs = 0x80;   // bus status: bus-off

// IR (3) and IER (4) share the bit positions
inline constexpr std::uint8_t ir_ri = 0x01;
inline constexpr std::uint8_t ir_ti = 0x02;
inline constexpr std::uint8_t ir_ei = 0x04;
inline constexpr std::uint8_t ir_doi = 0x08;
inline constexpr std::uint8_t ir_wui = 0x10;
inline constexpr std::uint8_t ir_epi = 0x20;
inline constexpr std::uint8_t ir_ali = 0x40;
inline constexpr std::uint8_t ir_bei = 0x80;

// CDR (31)
inline constexpr std::uint8_t cdr_pelican = 0x80;
inline constexpr std::uint8_t cdr_reserved = 0x10;    // reads 0
inline constexpr std::uint8_t cdr_reset_only = 0xE0;  // CAN mode, CBP, RXINTEN

// ECC (12): error code (bits 7..6), direction (bit 5, 1 = receiving), segment (bits 4..0)
inline constexpr std::uint8_t ecc_bit = 0x00;
inline constexpr std::uint8_t ecc_form = 0x40;
inline constexpr std::uint8_t ecc_stuff = 0x80;
inline constexpr std::uint8_t ecc_other = 0xC0;
inline constexpr std::uint8_t ecc_rx = 0x20;
inline constexpr std::uint8_t seg_crc_sequence = 0x08;
inline constexpr std::uint8_t seg_data_field = 0x0A;
inline constexpr std::uint8_t seg_crc_delimiter = 0x18;
inline constexpr std::uint8_t seg_ack_slot = 0x19;

// Bus-free: 11 consecutive recessive bits; bus-off recovery waits for 128 of them.
inline constexpr std::uint32_t bus_free_bits = 11;
inline constexpr std::uint32_t recovery_sequences = 128;
// After an error: error flag 6, error delimiter 8, intermission 3; an error-passive transmitter
// then suspends transmission for 8 more bits.
inline constexpr std::uint32_t error_frame_bits = 6 + 8 + 3;
inline constexpr std::uint32_t suspend_bits = 8;
// Where a bit error is modelled: the first data bit (SOF, 11 id bits, RTR, IDE, r0, DLC = 19 bits).
inline constexpr std::uint32_t bit_error_at = 20;

}  // namespace cpsdrive::board::sja1000_bits
