// cpsdrive::board the emulated FPGA board's building blocks: board time, interrupt lines and the
// interface every peripheral model implements. Host-only code (C++20, the standard library):
// the board stands in for the hardware, it is never part of the portable firmware.
#pragma once

#include <cstdint>
#include <limits>

namespace cpsdrive::board {

// Board time in CPU clock cycles (fw::board::cpu_hz) since power-on.
using cycles = std::uint64_t;
inline constexpr cycles never = std::numeric_limits<cycles>::max();

// A level-sensitive interrupt request line, as AXI IP drives its interrupt output.
class irq_line {
 public:
  void set(bool level) noexcept { level_ = level; }
  bool level() const noexcept { return level_; }

 private:
  bool level_ = false;
};

// One register block on the board's bus. The bus brings a model to the current time before
// every access (advance_to), so a model computes time-dependent state (a timer's count, the
// bytes a UART has shifted out) lazily; next_event tells the bus when the model would change
// by itself (raise an interrupt), so idle time can be skipped without missing it.
class peripheral {
 public:
  virtual ~peripheral() = default;
  virtual const char* name() const = 0;
  // `offset` is relative to the model's base; `bytes` is 1, 2 or 4. Reads may have side effects.
  virtual std::uint32_t read(std::uint32_t offset, unsigned bytes) = 0;
  virtual void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) = 0;
  // Brings the model's state to time `now` (never earlier than the last call).
  virtual void advance_to(cycles now) { now_ = now; }
  // The earliest time > now at which the model changes state on its own; `never` if none.
  virtual cycles next_event() const { return never; }
  // Power-on (and board) reset: registers to their reset values.
  virtual void reset() {}

 protected:
  cycles now_ = 0;
};

}  // namespace cpsdrive::board
