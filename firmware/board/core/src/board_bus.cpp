// cpsdrive::board address decoding, bus errors and board time (board_bus.hpp).
#include "cpsdrive/board/board_bus.hpp"

#include <algorithm>
#include <stdexcept>

namespace cpsdrive::board {

void board_bus::map(std::uint32_t base, std::uint32_t size, peripheral& p) {
  if (size == 0) throw std::invalid_argument(std::string("board_bus: ") + p.name() + " mapped with size 0");
  const std::uint64_t end = std::uint64_t{base} + size;
  if (end > (std::uint64_t{1} << 32)) {
    throw std::invalid_argument(std::string("board_bus: ") + p.name() +
                                " ends beyond the 32-bit address space");
  }
  for (const window& w : windows_) {
    const std::uint64_t w_end = std::uint64_t{w.base} + w.size;
    if (base < w_end && w.base < end) {
      throw std::invalid_argument(std::string("board_bus: ") + p.name() + " overlaps " + w.p->name());
    }
  }
  windows_.push_back({base, size, &p});
  std::sort(windows_.begin(), windows_.end(),
            [](const window& a, const window& b) { return a.base < b.base; });
  p.advance_to(now_);
  refresh_next_event();
}

board_bus::window* board_bus::decode(std::uint32_t addr, unsigned bytes) {
  auto it = std::upper_bound(windows_.begin(), windows_.end(), addr,
                             [](std::uint32_t a, const window& w) { return a < w.base; });
  if (it == windows_.begin()) return nullptr;
  window& w = *(it - 1);
  if (std::uint64_t{addr} + bytes > std::uint64_t{w.base} + w.size) return nullptr;
  return &w;
}

peripheral* board_bus::find(std::uint32_t addr, std::uint32_t* offset) const {
  auto* self = const_cast<board_bus*>(this);
  window* w = self->decode(addr, 1);
  if (!w) return nullptr;
  if (offset) *offset = addr - w->base;
  return w->p;
}

bool board_bus::read(std::uint32_t addr, unsigned bytes, std::uint32_t* value) {
  window* w = decode(addr, bytes);
  if (!w) {
    errors_.push_back({addr, bytes, false, now_});
    *value = 0;
    return false;
  }
  w->p->advance_to(now_);
  *value = w->p->read(addr - w->base, bytes);
  refresh_next_event();
  return true;
}

bool board_bus::write(std::uint32_t addr, std::uint32_t value, unsigned bytes) {
  window* w = decode(addr, bytes);
  if (!w) {
    errors_.push_back({addr, bytes, true, now_});
    return false;
  }
  w->p->advance_to(now_);
  w->p->write(addr - w->base, value, bytes);
  refresh_next_event();
  return true;
}

void board_bus::advance_to(cycles t) {
  if (t <= now_) return;
  now_ = t;
  for (window& w : windows_) w.p->advance_to(now_);
  refresh_next_event();
}

void board_bus::reset_all() {
  for (window& w : windows_) {
    w.p->reset();
    w.p->advance_to(now_);
  }
  refresh_next_event();
}

void board_bus::refresh_next_event() {
  if (settle_) settle_();
  next_event_ = never;
  for (const window& w : windows_) next_event_ = std::min(next_event_, w.p->next_event());
}

}  // namespace cpsdrive::board
