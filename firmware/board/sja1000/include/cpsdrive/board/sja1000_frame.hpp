// cpsdrive::board frames as the SJA1000 model handles them, and their byte layout in the controller's
// TX buffer and RX FIFO (SJA1000 datasheet, PeliCAN mode, "Transmit buffer" / "Receive buffer"):
//
//   byte 0      frame information: FF (bit 7, extended), RTR (bit 6), DLC (bits 3..0)
//   standard    byte 1 = ID.28..21, byte 2 = ID.20..18 in bits 7..5 (+ RTR in bit 4 when received),
//               data from byte 3
//   extended    bytes 1..3 = ID.28..5, byte 4 = ID.4..0 in bits 7..3 (+ RTR in bit 2 when received),
//               data from byte 5
//
// (ID.28..18 of a standard frame are its 11 identifier bits, as the datasheet numbers them.) The
// controller handles every kind of classic frame; the emulated bus (can_wire) carries only what the
// firmware's frame type can hold: standard data frames.
#pragma once

#include <array>
#include <cstdint>

#include "cpsdrive/fw/can_frame.h"

namespace cpsdrive::board {

struct sja1000_frame {
  std::uint32_t id = 0;   // 11 bits, or 29 when extended
  bool extended = false;  // FF
  bool rtr = false;       // remote frame
  std::uint8_t dlc = 0;   // as sent, 0..15 (more than 8 still carries 8 bytes)
  std::array<std::uint8_t, 8> data{};

  // Data bytes on the wire and in the FIFO: none for a remote frame, at most 8.
  unsigned data_bytes() const noexcept { return rtr ? 0U : (dlc > 8 ? 8U : dlc); }
  bool operator==(const sja1000_frame&) const = default;
};

// A classic standard data frame (the firmware's and the emulated bus's frame type).
sja1000_frame from_fw_frame(const fw::can_frame& f) noexcept;
// The same frame as fw::can_frame; false when it is extended or remote (the wire cannot carry it).
// A DLC above 8 becomes 8, the bytes that were sent.
bool to_fw_frame(const sja1000_frame& f, fw::can_frame* out) noexcept;

inline constexpr unsigned sja1000_buffer_bytes = 13;  // frame info + 4 id bytes + 8 data bytes
using sja1000_buffer = std::array<std::uint8_t, sja1000_buffer_bytes>;

// The frame as the RX FIFO stores it; returns how many bytes that is (3 or 5, plus the data bytes).
unsigned encode_rx_layout(const sja1000_frame& f, sja1000_buffer* out) noexcept;
// The frame the TX buffer describes (the id bits marked "don't care" in the datasheet are ignored).
sja1000_frame decode_tx_buffer(const sja1000_buffer& buffer) noexcept;
// Bytes a frame with this frame-information byte occupies in the RX FIFO.
unsigned rx_layout_length(std::uint8_t frame_info) noexcept;

// Bits of the frame on the wire, the 3-bit interframe space included: exact (bit stuffing counted)
// for standard data frames (cpsdrive/fw/can_bits.h), worst-case stuffing for extended and remote
// frames (the bus load convention of inproc_bus and can-utils).
std::uint32_t wire_bits(const sja1000_frame& f) noexcept;
// Bits from the start of frame up to and including the ACK slot, where a transmitter notices that
// no node acknowledged (same stuffing convention as wire_bits).
std::uint32_t bits_to_ack_slot(const sja1000_frame& f) noexcept;

}  // namespace cpsdrive::board
