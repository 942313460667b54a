// cpsdrive::board SJA1000 frame layouts and bit lengths (sja1000_frame.hpp).
#include "cpsdrive/board/sja1000_frame.hpp"

#include <algorithm>

#include "cpsdrive/fw/can_bits.h"

namespace cpsdrive::board {
namespace {

constexpr std::uint8_t info_ff = 0x80;
constexpr std::uint8_t info_rtr = 0x40;
constexpr std::uint8_t info_dlc = 0x0F;

// Bits subject to stuffing (SOF .. CRC) before stuffing: 34 standard, 54 extended, plus the data.
std::uint32_t stuffed_region(const sja1000_frame& f) noexcept {
  return (f.extended ? 54U : 34U) + 8U * f.data_bytes();
}

bool exact_case(const sja1000_frame& f) noexcept {
  return !f.extended && !f.rtr;
}

fw::can_frame as_fw(const sja1000_frame& f) noexcept {
  fw::can_frame out{};
  out.id = f.id & fw::can_max_std_id;
  out.dlc = static_cast<std::uint8_t>(f.data_bytes());
  std::copy(f.data.begin(), f.data.end(), out.data);
  return out;
}

}  // namespace

sja1000_frame from_fw_frame(const fw::can_frame& f) noexcept {
  sja1000_frame out;
  out.id = f.id & fw::can_max_std_id;
  out.dlc = f.dlc > fw::can_max_dlc ? fw::can_max_dlc : f.dlc;
  std::copy(f.data, f.data + 8, out.data.begin());
  return out;
}

bool to_fw_frame(const sja1000_frame& f, fw::can_frame* out) noexcept {
  if (f.extended || f.rtr) return false;
  *out = as_fw(f);
  // Bytes beyond the DLC are not on the wire: the receiver must not see the sender's stale buffer.
  std::fill(out->data + out->dlc, out->data + 8, std::uint8_t{0});
  return true;
}

unsigned encode_rx_layout(const sja1000_frame& f, sja1000_buffer* out) noexcept {
  sja1000_buffer& b = *out;
  b.fill(0);
  b[0] =
      static_cast<std::uint8_t>((f.extended ? info_ff : 0U) | (f.rtr ? info_rtr : 0U) | (f.dlc & info_dlc));
  unsigned n = 1;
  if (f.extended) {
    b[n++] = static_cast<std::uint8_t>(f.id >> 21);
    b[n++] = static_cast<std::uint8_t>(f.id >> 13);
    b[n++] = static_cast<std::uint8_t>(f.id >> 5);
    b[n++] = static_cast<std::uint8_t>(((f.id & 0x1FU) << 3) | (f.rtr ? 0x04U : 0U));
  } else {
    b[n++] = static_cast<std::uint8_t>(f.id >> 3);
    b[n++] = static_cast<std::uint8_t>(((f.id & 0x7U) << 5) | (f.rtr ? 0x10U : 0U));
  }
  for (unsigned i = 0; i < f.data_bytes(); ++i) b[n++] = f.data[i];
  return n;
}

sja1000_frame decode_tx_buffer(const sja1000_buffer& b) noexcept {
  sja1000_frame f;
  f.extended = (b[0] & info_ff) != 0;
  f.rtr = (b[0] & info_rtr) != 0;
  f.dlc = static_cast<std::uint8_t>(b[0] & info_dlc);
  unsigned n;
  if (f.extended) {
    f.id = (std::uint32_t{b[1]} << 21) | (std::uint32_t{b[2]} << 13) | (std::uint32_t{b[3]} << 5) |
           (std::uint32_t{b[4]} >> 3);
    n = 5;
  } else {
    f.id = (std::uint32_t{b[1]} << 3) | (std::uint32_t{b[2]} >> 5);
    n = 3;
  }
  for (unsigned i = 0; i < f.data_bytes(); ++i) f.data[i] = b[n + i];
  return f;
}

unsigned rx_layout_length(std::uint8_t frame_info) noexcept {
  const bool extended = (frame_info & info_ff) != 0;
  const bool rtr = (frame_info & info_rtr) != 0;
  const unsigned dlc = frame_info & info_dlc;
  return (extended ? 5U : 3U) + (rtr ? 0U : std::min(dlc, 8U));
}

std::uint32_t wire_bits(const sja1000_frame& f) noexcept {
  if (exact_case(f)) return fw::can_frame_bits_exact(as_fw(f)).total_bits;
  const std::uint32_t g = stuffed_region(f);
  return g + fw::can_frame_tail_bits + (g - 1U) / 4U;
}

std::uint32_t bits_to_ack_slot(const sja1000_frame& f) noexcept {
  constexpr std::uint32_t crc_delimiter_and_ack_slot = 2;
  if (exact_case(f)) {
    const fw::can_frame_bit_count c = fw::can_frame_bits_exact(as_fw(f));
    return c.stuffed_region_bits + c.stuff_bits + crc_delimiter_and_ack_slot;
  }
  const std::uint32_t g = stuffed_region(f);
  return g + (g - 1U) / 4U + crc_delimiter_and_ack_slot;
}

}  // namespace cpsdrive::board
