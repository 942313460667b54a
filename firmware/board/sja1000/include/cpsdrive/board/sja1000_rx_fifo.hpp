// cpsdrive::board the SJA1000's 64-byte receive FIFO (datasheet 6.4.14, 6.4.16, 6.4.17): received
// frames are stored back to back in their RX layout (sja1000_frame.hpp), wrapping round the end of
// the RAM. RBSA is the RAM address of the frame the CPU sees in the receive buffer window (CAN
// addresses 16..28, which also wrap), RMC the number of complete frames stored. A frame that does not
// fit in the free space is not stored at all (the caller signals the data overrun).
#pragma once

#include <array>
#include <cstdint>

#include "cpsdrive/board/sja1000_frame.hpp"

namespace cpsdrive::board {

class sja1000_rx_fifo {
 public:
  static constexpr unsigned ram_bytes = 64;

  // Appends a frame's RX layout; false (nothing stored) when its n bytes do not fit.
  bool push(const sja1000_buffer& bytes, unsigned n) noexcept;
  // Release receive buffer: RBSA moves past the current frame. No-op when empty.
  void release() noexcept;
  // Reset mode: the FIFO is emptied, RBSA stays where it was (the datasheet's software reset).
  void clear() noexcept;
  // Hardware reset: empty, RBSA 0.
  void power_on() noexcept;
  // RBSA written in reset mode (FIFO empty): where the next frame will be stored and read.
  void set_start(std::uint8_t address) noexcept { start_ = address % ram_bytes; }

  std::uint8_t start() const noexcept { return static_cast<std::uint8_t>(start_); }  // RBSA
  unsigned messages() const noexcept { return messages_; }                           // RMC
  unsigned used() const noexcept { return used_; }
  // Byte i (0..12) of the receive buffer window: RAM[(RBSA + i) mod 64], whatever it holds.
  std::uint8_t window(unsigned i) const noexcept { return ram_[(start_ + i) % ram_bytes]; }
  // The RAM itself (CAN addresses 32..95).
  std::uint8_t ram(unsigned address) const noexcept { return ram_[address % ram_bytes]; }

 private:
  std::array<std::uint8_t, ram_bytes> ram_{};
  unsigned start_ = 0;
  unsigned used_ = 0;
  unsigned messages_ = 0;
};

}  // namespace cpsdrive::board
