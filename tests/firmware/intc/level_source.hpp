// A level-interrupt source for the INTC tests: a one-register model whose line the test raises from
// the host side (raise) and the firmware quiets through the bus (write 1 to offset 0), as a
// peripheral's status bit with write-1-to-clear would. An optional raise time lets the line go high
// inside advance_to, the way a real model's timer event does.
#pragma once

#include <cstdint>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::test {

class level_source final : public board::peripheral {
 public:
  const char* name() const override { return "level_source"; }
  std::uint32_t read(std::uint32_t, unsigned) override { return line_.level() ? 1u : 0u; }
  void write(std::uint32_t, std::uint32_t value, unsigned) override {
    if (value & 1u) line_.set(false);
    ++writes_;
  }
  void advance_to(board::cycles now) override {
    peripheral::advance_to(now);
    if (now >= raise_at_) {
      line_.set(true);
      raise_at_ = board::never;
    }
  }
  board::cycles next_event() const override { return raise_at_; }

  void raise() { line_.set(true); }
  void raise_at(board::cycles t) { raise_at_ = t; }
  const board::irq_line& irq() const { return line_; }
  unsigned writes() const { return writes_; }

 private:
  board::irq_line line_;
  board::cycles raise_at_ = board::never;
  unsigned writes_ = 0;
};

}  // namespace cpsdrive::test
