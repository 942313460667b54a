// tests/firmware/rv32core: a test-only interrupt source the assembly images drive themselves.
// +0: write the line's level now (0 / 1), read it back; +4: write N to raise the line N cycles
// later (announced through next_event, as a real peripheral's timeout would be).
#pragma once

#include <cstdint>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board::testing {

class irq_trigger final : public peripheral {
 public:
  static constexpr std::uint32_t base = 0x10001000u;
  static constexpr std::uint32_t window = 0x100u;

  const char* name() const override { return "irq_trigger"; }
  std::uint32_t read(std::uint32_t offset, unsigned) override {
    return offset == 0 && line_.level() ? 1u : 0u;
  }
  void write(std::uint32_t offset, std::uint32_t value, unsigned) override {
    if (offset == 0) {
      line_.set(value != 0);
      raise_at_ = never;
    } else if (offset == 4) {
      raise_at_ = now_ + value;
    }
  }
  void advance_to(cycles now) override {
    now_ = now;
    if (now_ >= raise_at_) {
      line_.set(true);
      raised_when_ = raise_at_;
      raise_at_ = never;
    }
  }
  cycles next_event() const override { return raise_at_; }
  void reset() override {
    line_.set(false);
    raise_at_ = never;
  }

  irq_line& line() noexcept { return line_; }
  cycles raised_when() const noexcept { return raised_when_; }

 private:
  irq_line line_;
  cycles raise_at_ = never;
  cycles raised_when_ = never;
};

}  // namespace cpsdrive::board::testing
