// cpsdrive::board the board's address decoder and clock: maps peripheral models (and memories)
// into the 32-bit bus address space, routes accesses, keeps board time and tells the processor
// model when the next peripheral event is due. An access to no model is recorded as a bus error
// (a real AXI interconnect answers DECERR): the hosted processor counts it, the rv32 core traps.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

struct bus_error {
  std::uint32_t addr = 0;
  unsigned bytes = 0;
  bool write = false;
  cycles when = 0;
};

class board_bus {
 public:
  // Maps `p` at [base, base + size). Throws std::invalid_argument naming both models on overlap.
  void map(std::uint32_t base, std::uint32_t size, peripheral& p);

  // Accesses at board time now(). false (and a recorded bus_error) when no model is mapped there or
  // the access crosses the end of a window; a failed read yields 0.
  bool read(std::uint32_t addr, unsigned bytes, std::uint32_t* value);
  bool write(std::uint32_t addr, std::uint32_t value, unsigned bytes);

  cycles now() const noexcept { return now_; }
  // Moves board time forward to t (no-op for t <= now) and brings every model to it.
  void advance_to(cycles t);
  // The earliest next_event() of the mapped models (recomputed after every access and advance).
  cycles next_event() const noexcept { return next_event_; }
  // Runs after every access, advance, reset and refresh, once the models have settled: where a
  // model that combines other models' outputs (the interrupt controller sampling its level inputs)
  // brings its own outputs up to date, so a processor never sees a stale interrupt line.
  void set_settle_hook(std::function<void()> hook) { settle_ = std::move(hook); }
  // Recomputes next_event() after a model changed from the host side (a wheel speed set, a frame
  // delivered) rather than through a bus access.
  void refresh() { refresh_next_event(); }
  // Resets every model (board reset) without moving time.
  void reset_all();

  const std::vector<bus_error>& errors() const noexcept { return errors_; }
  void clear_errors() { errors_.clear(); }
  // The model mapped at addr, or nullptr.
  peripheral* find(std::uint32_t addr, std::uint32_t* offset = nullptr) const;

 private:
  struct window {
    std::uint32_t base, size;
    peripheral* p;
  };
  window* decode(std::uint32_t addr, unsigned bytes);
  void refresh_next_event();

  std::vector<window> windows_;
  std::vector<bus_error> errors_;
  cycles now_ = 0;
  cycles next_event_ = never;
  std::function<void()> settle_;
};

}  // namespace cpsdrive::board
