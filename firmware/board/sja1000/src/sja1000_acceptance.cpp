// cpsdrive::board the SJA1000 acceptance filter (sja1000_acceptance.hpp).
#include "cpsdrive/board/sja1000_acceptance.hpp"

namespace cpsdrive::board {
namespace {

// The bits of `compare` (a mask of the positions that take part) where message and code differ and
// the mask register does not say "don't care".
bool matches(std::uint8_t message, std::uint8_t code, std::uint8_t mask, std::uint8_t compare) noexcept {
  return ((message ^ code) & static_cast<std::uint8_t>(~mask) & compare) == 0;
}

// The frame's identifier and RTR as they line up with ACR0 / ACR1 (standard) or ACR0..3 (extended).
std::array<std::uint8_t, 4> id_bytes(const sja1000_frame& f) noexcept {
  if (f.extended) {
    return {static_cast<std::uint8_t>(f.id >> 21), static_cast<std::uint8_t>(f.id >> 13),
            static_cast<std::uint8_t>(f.id >> 5),
            static_cast<std::uint8_t>(((f.id & 0x1FU) << 3) | (f.rtr ? 0x04U : 0U))};
  }
  return {static_cast<std::uint8_t>(f.id >> 3),
          static_cast<std::uint8_t>(((f.id & 0x7U) << 5) | (f.rtr ? 0x10U : 0U)), 0, 0};
}

bool single_filter(const sja1000_acceptance& a, const sja1000_frame& f) noexcept {
  const auto m = id_bytes(f);
  const auto& c = a.code;
  const auto& k = a.mask;
  if (f.extended) {
    return matches(m[0], c[0], k[0], 0xFF) && matches(m[1], c[1], k[1], 0xFF) &&
           matches(m[2], c[2], k[2], 0xFF) && matches(m[3], c[3], k[3], 0xFC);
  }
  const unsigned n = f.data_bytes();
  return matches(m[0], c[0], k[0], 0xFF) && matches(m[1], c[1], k[1], 0xF0) &&
         (n < 1 || matches(f.data[0], c[2], k[2], 0xFF)) && (n < 2 || matches(f.data[1], c[3], k[3], 0xFF));
}

bool dual_filter(const sja1000_acceptance& a, const sja1000_frame& f) noexcept {
  const auto m = id_bytes(f);
  const auto& c = a.code;
  const auto& k = a.mask;
  if (f.extended) {
    const bool first = matches(m[0], c[0], k[0], 0xFF) && matches(m[1], c[1], k[1], 0xFF);
    const bool second = matches(m[0], c[2], k[2], 0xFF) && matches(m[1], c[3], k[3], 0xFF);
    return first || second;
  }
  const bool has_data = f.data_bytes() >= 1;
  const std::uint8_t d0 = f.data[0];
  const bool first = matches(m[0], c[0], k[0], 0xFF) && matches(m[1], c[1], k[1], 0xF0) &&
                     (!has_data || (matches(static_cast<std::uint8_t>(d0 >> 4), c[1], k[1], 0x0F) &&
                                    matches(static_cast<std::uint8_t>(d0 & 0x0FU), c[3], k[3], 0x0F)));
  const bool second = matches(m[0], c[2], k[2], 0xFF) && matches(m[1], c[3], k[3], 0xF0);
  return first || second;
}

}  // namespace

bool sja1000_accepts(const sja1000_acceptance& filter, const sja1000_frame& frame) noexcept {
  return filter.single ? single_filter(filter, frame) : dual_filter(filter, frame);
}

}  // namespace cpsdrive::board
