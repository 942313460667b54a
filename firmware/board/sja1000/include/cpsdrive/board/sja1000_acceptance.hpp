// cpsdrive::board the SJA1000's acceptance filter (datasheet 6.4.15): four code bytes ACR0..3 and four
// mask bytes AMR0..3 (a mask bit of 1 = "don't care"), compared with the received frame's identifier,
// RTR bit and first data bytes in one of two configurations selected by MOD.AFM:
//
// single filter (AFM = 1), one 32-bit filter
//   standard   ACR0 = ID.28..21, ACR1.7..5 = ID.20..18, ACR1.4 = RTR (ACR1.3..0 unused),
//              ACR2 = data byte 1, ACR3 = data byte 2
//   extended   ACR0..ACR2 = ID.28..5, ACR3.7..3 = ID.4..0, ACR3.2 = RTR (ACR3.1..0 unused)
// dual filter (AFM = 0), two short filters, the frame passes when either accepts it
//   standard   filter 1: ACR0, ACR1.7..4 = ID + RTR, ACR1.3..0 = data byte 1 bits 7..4,
//                        ACR3.3..0 = data byte 1 bits 3..0
//              filter 2: ACR2, ACR3.7..4 = ID + RTR
//   extended   filter 1: ACR0, ACR1 = ID.28..13; filter 2: ACR2, ACR3 = ID.28..13
//
// Data bytes a frame does not have (a remote frame, a short DLC) are not compared: the datasheet says
// so for dual filter 1 ("a message may pass filter 1 if the first part up to the RTR bit signals
// acceptance"), and the model applies the same rule to the single filter's two data bytes.
#pragma once

#include <array>
#include <cstdint>

#include "cpsdrive/board/sja1000_frame.hpp"

namespace cpsdrive::board {

struct sja1000_acceptance {
  std::array<std::uint8_t, 4> code{};  // ACR0..3
  std::array<std::uint8_t, 4> mask{};  // AMR0..3
  bool single = false;                 // MOD.AFM
};

bool sja1000_accepts(const sja1000_acceptance& filter, const sja1000_frame& frame) noexcept;

}  // namespace cpsdrive::board
