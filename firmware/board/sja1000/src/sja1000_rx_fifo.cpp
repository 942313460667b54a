// cpsdrive::board the SJA1000 receive FIFO (sja1000_rx_fifo.hpp).
#include "cpsdrive/board/sja1000_rx_fifo.hpp"

namespace cpsdrive::board {

bool sja1000_rx_fifo::push(const sja1000_buffer& bytes, unsigned n) noexcept {
  if (n == 0 || n > bytes.size() || used_ + n > ram_bytes) return false;
  const unsigned write = start_ + used_;
  for (unsigned i = 0; i < n; ++i) ram_[(write + i) % ram_bytes] = bytes[i];
  used_ += n;
  ++messages_;
  return true;
}

void sja1000_rx_fifo::release() noexcept {
  if (messages_ == 0) return;
  const unsigned n = rx_layout_length(ram_[start_]);
  start_ = (start_ + n) % ram_bytes;
  used_ -= n;
  --messages_;
}

void sja1000_rx_fifo::clear() noexcept {
  used_ = 0;
  messages_ = 0;
}

void sja1000_rx_fifo::power_on() noexcept {
  ram_.fill(0);
  start_ = 0;
  clear();
}

}  // namespace cpsdrive::board
